/* model.h: the contract between one test model (NAME/model.c) and the shared FMI 2.0 layer
 * (fmu_common.c). A model sees plain arrays of values indexed by value reference, one array
 * per FMI type; it never sees the C API, the state machine or the callbacks. */
#ifndef RAILBRIDGE_TEST_MODEL_H
#define RAILBRIDGE_TEST_MODEL_H

#include "fmi2.h"

#define MODEL_MAX_VARIABLES 16
#define MODEL_MAX_STRING 256

typedef struct {
    fmi2Real time;
    fmi2Real real[MODEL_MAX_VARIABLES];
    fmi2Integer integer[MODEL_MAX_VARIABLES];
    fmi2Boolean boolean[MODEL_MAX_VARIABLES];
    char string[MODEL_MAX_VARIABLES][MODEL_MAX_STRING];
} ModelData;

/* What a model defines (one const instance named MODEL in its model.c). The value counts are
 * the number of value references per type (0 .. n-1). The hooks return NULL on success or a
 * static message naming the problem (the FMI layer logs it and returns fmi2Error). */
typedef struct {
    size_t n_real, n_integer, n_boolean, n_string;
    void (*set_start_values)(ModelData *m);
    const char *(*initialize)(ModelData *m);
    const char *(*do_step)(ModelData *m, fmi2Real h);
} Model;

extern const Model MODEL;

#endif
