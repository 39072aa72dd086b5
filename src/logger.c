/* The FMU's callbacks that stable Rust cannot write itself.
 *
 * fmi2CallbackLogger is a C variadic function (FMI 2.0 §2.1.5): this shim formats the message
 * with vsnprintf and forwards (componentEnvironment, instanceName, status, category, message)
 * to railbridge_fmi2_log, written in Rust. allocateMemory/freeMemory are calloc/free. */

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

/* Defined in src/binding.rs; never unwinds. */
extern void railbridge_fmi2_log(void *environment, const char *instance_name, int status,
                                const char *category, const char *message);

void railbridge_fmi2_logger(void *environment, const char *instance_name, int status,
                            const char *category, const char *message, ...) {
    char small[512];
    va_list args;
    int length;

    if (message == NULL) {
        railbridge_fmi2_log(environment, instance_name, status, category, "");
        return;
    }

    va_start(args, message);
    length = vsnprintf(small, sizeof small, message, args);
    va_end(args);

    if (length < 0) {
        /* An encoding error: forward the unformatted message rather than nothing. */
        railbridge_fmi2_log(environment, instance_name, status, category, message);
        return;
    }
    if ((size_t)length < sizeof small) {
        railbridge_fmi2_log(environment, instance_name, status, category, small);
        return;
    }

    /* Too long for the stack buffer: format again into one of the right size. */
    char *large = malloc((size_t)length + 1);
    if (large == NULL) {
        railbridge_fmi2_log(environment, instance_name, status, category, small);
        return;
    }
    va_start(args, message);
    vsnprintf(large, (size_t)length + 1, message, args);
    va_end(args);
    railbridge_fmi2_log(environment, instance_name, status, category, large);
    free(large);
}

void *railbridge_fmi2_allocate_memory(size_t n_objects, size_t size) {
    return calloc(n_objects, size);
}

void railbridge_fmi2_free_memory(void *object) {
    free(object);
}
