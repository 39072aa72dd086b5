/* fmu_common.c: the FMI 2.0 Co-Simulation layer shared by the test FMUs. It owns the instance,
 * the state machine (which call is legal in which state), argument checks and logging, and
 * turns a model hook's failure into fmi2Error plus one log line. The model (MODEL, see model.h)
 * only computes. Unsupported optional capabilities (FMU state, derivatives, asynchronous steps)
 * return fmi2Error with a log message, as the modelDescription.xml flags announce.
 *
 * Build: cc -shared -fPIC -DFMU_GUID='"{...}"' common/fmu_common.c NAME/model.c
 * -DRAILBRIDGE_TEST_OMIT_DO_STEP leaves fmi2DoStep out (an FMU with a missing symbol). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2.h"
#include "model.h"

#ifndef FMU_GUID
#error "FMU_GUID must be defined (the guid attribute of the model's modelDescription.xml)"
#endif

typedef enum {
    STATE_INSTANTIATED = 1 << 0,
    STATE_INITIALIZATION_MODE = 1 << 1,
    STATE_STEP_COMPLETE = 1 << 2,
    STATE_TERMINATED = 1 << 3,
    STATE_ERROR = 1 << 4
} State;

/* Which call is legal in which state (FMI 2.0.4, figure 5 of section 4.2.4). */
#define ANY_STATE                                                                                  \
    (STATE_INSTANTIATED | STATE_INITIALIZATION_MODE | STATE_STEP_COMPLETE | STATE_TERMINATED |     \
     STATE_ERROR)
#define LEGAL_SETUP_EXPERIMENT STATE_INSTANTIATED
#define LEGAL_ENTER_INITIALIZATION STATE_INSTANTIATED
#define LEGAL_EXIT_INITIALIZATION STATE_INITIALIZATION_MODE
#define LEGAL_TERMINATE STATE_STEP_COMPLETE
#define LEGAL_GET (STATE_INITIALIZATION_MODE | STATE_STEP_COMPLETE | STATE_TERMINATED | STATE_ERROR)
#define LEGAL_SET (STATE_INSTANTIATED | STATE_INITIALIZATION_MODE | STATE_STEP_COMPLETE)
#define LEGAL_DO_STEP STATE_STEP_COMPLETE

typedef struct {
    char *name;
    fmi2CallbackFunctions callbacks;
    fmi2Boolean logging_on;
    State state;
    ModelData data;
} Instance;

static void log_message(const Instance *inst, fmi2Status status, const char *category,
                        const char *message) {
    if (inst == NULL || inst->callbacks.logger == NULL) {
        return;
    }
    if (status == fmi2OK && !inst->logging_on) {
        return;
    }
    /* The message is passed as the format: keep '%' out of it. */
    char safe[512];
    size_t n = 0;
    for (const char *p = message; *p != '\0' && n + 1 < sizeof safe; p++) {
        safe[n++] = (*p == '%') ? '#' : *p;
    }
    safe[n] = '\0';
    inst->callbacks.logger(inst->callbacks.componentEnvironment, inst->name, status, category,
                           safe);
}

static fmi2Status fail(Instance *inst, const char *function, const char *what) {
    char message[512];
    snprintf(message, sizeof message, "%s: %s", function, what);
    log_message(inst, fmi2Error, "logStatusError", message);
    return fmi2Error;
}

/* Checks the instance pointer and the state; on an illegal call logs and returns 0. */
static int legal(Instance *inst, const char *function, int states) {
    if (inst == NULL) {
        return 0;
    }
    if ((inst->state & states) == 0) {
        fail(inst, function, "illegal call in the current state");
        return 0;
    }
    return 1;
}

static int check_references(Instance *inst, const char *function, const fmi2ValueReference vr[],
                            size_t nvr, size_t count, const void *values) {
    if (nvr > 0 && (vr == NULL || values == NULL)) {
        fail(inst, function, "null array argument");
        return 0;
    }
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] >= count) {
            fail(inst, function, "unknown value reference");
            return 0;
        }
    }
    return 1;
}

const char *fmi2GetTypesPlatform(void) { return "default"; }

const char *fmi2GetVersion(void) { return "2.0"; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    Instance *inst = c;
    (void)nCategories;
    (void)categories;
    if (!legal(inst, "fmi2SetDebugLogging", ANY_STATE)) {
        return fmi2Error;
    }
    inst->logging_on = loggingOn;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn) {
    (void)fmuResourceLocation;
    (void)visible;
    if (functions == NULL || instanceName == NULL) {
        return NULL;
    }
    Instance *inst = calloc(1, sizeof *inst);
    if (inst == NULL) {
        return NULL;
    }
    inst->name = strdup(instanceName);
    /* The callback struct has const members: copy it as bytes. */
    memcpy((void *)&inst->callbacks, functions, sizeof inst->callbacks);
    inst->logging_on = loggingOn;
    inst->state = STATE_INSTANTIATED;
    if (inst->name == NULL) {
        free(inst);
        return NULL;
    }
    const char *refusal = NULL;
    if (fmuType != fmi2CoSimulation) {
        refusal = "fmi2Instantiate: this FMU supports Co-Simulation only";
    } else if (fmuGUID == NULL || strcmp(fmuGUID, FMU_GUID) != 0) {
        refusal = "fmi2Instantiate: the GUID does not match this binary's " FMU_GUID;
    }
    if (refusal != NULL) {
        log_message(inst, fmi2Error, "logStatusError", refusal);
        free(inst->name);
        free(inst);
        return NULL;
    }
    MODEL.set_start_values(&inst->data);
    return inst;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *inst = c;
    if (inst == NULL) {
        return;
    }
    free(inst->name);
    free(inst);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined,
                               fmi2Real stopTime) {
    Instance *inst = c;
    (void)toleranceDefined;
    (void)tolerance;
    (void)stopTimeDefined;
    (void)stopTime;
    if (!legal(inst, "fmi2SetupExperiment", LEGAL_SETUP_EXPERIMENT)) {
        return fmi2Error;
    }
    inst->data.time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Instance *inst = c;
    if (!legal(inst, "fmi2EnterInitializationMode", LEGAL_ENTER_INITIALIZATION)) {
        return fmi2Error;
    }
    inst->state = STATE_INITIALIZATION_MODE;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *inst = c;
    if (!legal(inst, "fmi2ExitInitializationMode", LEGAL_EXIT_INITIALIZATION)) {
        return fmi2Error;
    }
    const char *error = MODEL.initialize(&inst->data);
    if (error != NULL) {
        inst->state = STATE_ERROR;
        return fail(inst, "fmi2ExitInitializationMode", error);
    }
    inst->state = STATE_STEP_COMPLETE;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    Instance *inst = c;
    if (!legal(inst, "fmi2Terminate", LEGAL_TERMINATE)) {
        return fmi2Error;
    }
    inst->state = STATE_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    Instance *inst = c;
    if (!legal(inst, "fmi2Reset", ANY_STATE)) {
        return fmi2Error;
    }
    memset(&inst->data, 0, sizeof inst->data);
    MODEL.set_start_values(&inst->data);
    inst->state = STATE_INSTANTIATED;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
    Instance *inst = c;
    if (!legal(inst, "fmi2GetReal", LEGAL_GET) ||
        !check_references(inst, "fmi2GetReal", vr, nvr, MODEL.n_real, value)) {
        return fmi2Error;
    }
    for (size_t i = 0; i < nvr; i++) {
        value[i] = inst->data.real[vr[i]];
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
    Instance *inst = c;
    if (!legal(inst, "fmi2GetInteger", LEGAL_GET) ||
        !check_references(inst, "fmi2GetInteger", vr, nvr, MODEL.n_integer, value)) {
        return fmi2Error;
    }
    for (size_t i = 0; i < nvr; i++) {
        value[i] = inst->data.integer[vr[i]];
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
    Instance *inst = c;
    if (!legal(inst, "fmi2GetBoolean", LEGAL_GET) ||
        !check_references(inst, "fmi2GetBoolean", vr, nvr, MODEL.n_boolean, value)) {
        return fmi2Error;
    }
    for (size_t i = 0; i < nvr; i++) {
        value[i] = inst->data.boolean[vr[i]];
    }
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
    Instance *inst = c;
    if (!legal(inst, "fmi2GetString", LEGAL_GET) ||
        !check_references(inst, "fmi2GetString", vr, nvr, MODEL.n_string, value)) {
        return fmi2Error;
    }
    for (size_t i = 0; i < nvr; i++) {
        value[i] = inst->data.string[vr[i]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
    Instance *inst = c;
    if (!legal(inst, "fmi2SetReal", LEGAL_SET) ||
        !check_references(inst, "fmi2SetReal", vr, nvr, MODEL.n_real, value)) {
        return fmi2Error;
    }
    for (size_t i = 0; i < nvr; i++) {
        inst->data.real[vr[i]] = value[i];
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
    Instance *inst = c;
    if (!legal(inst, "fmi2SetInteger", LEGAL_SET) ||
        !check_references(inst, "fmi2SetInteger", vr, nvr, MODEL.n_integer, value)) {
        return fmi2Error;
    }
    for (size_t i = 0; i < nvr; i++) {
        inst->data.integer[vr[i]] = value[i];
    }
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
    Instance *inst = c;
    if (!legal(inst, "fmi2SetBoolean", LEGAL_SET) ||
        !check_references(inst, "fmi2SetBoolean", vr, nvr, MODEL.n_boolean, value)) {
        return fmi2Error;
    }
    for (size_t i = 0; i < nvr; i++) {
        inst->data.boolean[vr[i]] = value[i] ? fmi2True : fmi2False;
    }
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
    Instance *inst = c;
    if (!legal(inst, "fmi2SetString", LEGAL_SET) ||
        !check_references(inst, "fmi2SetString", vr, nvr, MODEL.n_string, value)) {
        return fmi2Error;
    }
    for (size_t i = 0; i < nvr; i++) {
        if (value[i] == NULL || strlen(value[i]) >= MODEL_MAX_STRING) {
            return fail(inst, "fmi2SetString", "null or too long string");
        }
        strcpy(inst->data.string[vr[i]], value[i]);
    }
    return fmi2OK;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    (void)FMUstate;
    return fail(c, "fmi2GetFMUstate", "not supported (canGetAndSetFMUstate=false)");
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    (void)FMUstate;
    return fail(c, "fmi2SetFMUstate", "not supported (canGetAndSetFMUstate=false)");
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    (void)FMUstate;
    return fail(c, "fmi2FreeFMUstate", "not supported (canGetAndSetFMUstate=false)");
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size) {
    (void)FMUstate;
    (void)size;
    return fail(c, "fmi2SerializedFMUstateSize", "not supported (canSerializeFMUstate=false)");
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate,
                                 fmi2Byte serializedState[], size_t size) {
    (void)FMUstate;
    (void)serializedState;
    (void)size;
    return fail(c, "fmi2SerializeFMUstate", "not supported (canSerializeFMUstate=false)");
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate) {
    (void)serializedState;
    (void)size;
    (void)FMUstate;
    return fail(c, "fmi2DeSerializeFMUstate", "not supported (canSerializeFMUstate=false)");
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[]) {
    (void)vUnknown_ref;
    (void)nUnknown;
    (void)vKnown_ref;
    (void)nKnown;
    (void)dvKnown;
    (void)dvUnknown;
    return fail(c, "fmi2GetDirectionalDerivative",
                "not supported (providesDirectionalDerivative=false)");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return fail(c, "fmi2SetRealInputDerivatives", "not supported (canInterpolateInputs=false)");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                        size_t nvr, const fmi2Integer order[], fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return fail(c, "fmi2GetRealOutputDerivatives",
                "not supported (maxOutputDerivativeOrder=0)");
}

#ifndef RAILBRIDGE_TEST_OMIT_DO_STEP
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    Instance *inst = c;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!legal(inst, "fmi2DoStep", LEGAL_DO_STEP)) {
        return fmi2Error;
    }
    if (!(communicationStepSize > 0.0)) {
        return fail(inst, "fmi2DoStep", "the communication step size must be positive");
    }
    /* The master's time and ours differ only by rounding: take the master's. */
    inst->data.time = currentCommunicationPoint;
    const char *error = MODEL.do_step(&inst->data, communicationStepSize);
    if (error != NULL) {
        inst->state = STATE_ERROR;
        return fail(inst, "fmi2DoStep", error);
    }
    inst->data.time = currentCommunicationPoint + communicationStepSize;
    return fmi2OK;
}
#endif

fmi2Status fmi2CancelStep(fmi2Component c) {
    return fail(c, "fmi2CancelStep", "not supported (canRunAsynchronuously=false)");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)s;
    (void)value;
    /* No asynchronous step: there is never a pending status to inquire. */
    log_message(c, fmi2Discard, "logStatusDiscard", "fmi2GetStatus: no asynchronous step");
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    Instance *inst = c;
    if (!legal(inst, "fmi2GetRealStatus", ANY_STATE)) {
        return fmi2Error;
    }
    if (s != fmi2LastSuccessfulTime || value == NULL) {
        return fmi2Discard;
    }
    *value = inst->data.time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)c;
    (void)s;
    (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    Instance *inst = c;
    if (!legal(inst, "fmi2GetBooleanStatus", ANY_STATE)) {
        return fmi2Error;
    }
    if (s != fmi2Terminated || value == NULL) {
        return fmi2Discard;
    }
    *value = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)c;
    (void)s;
    (void)value;
    return fmi2Discard;
}
