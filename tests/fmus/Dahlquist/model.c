/* Dahlquist: the test equation dx/dt = k x, one explicit Euler step per communication step,
 * so after n steps of size h the state is x0 (1 + k h)^n exactly (up to rounding). doStep
 * fails (fmi2Error) once |x| exceeds x_max: an FMU error status for the master to report. */
#include <math.h>

#include "model.h"

enum { VR_X, VR_K, VR_X0, VR_X_MAX, N_REAL };

static void set_start_values(ModelData *m) {
    m->real[VR_X] = 1.0;
    m->real[VR_K] = -1.0;
    m->real[VR_X0] = 1.0;
    m->real[VR_X_MAX] = 1e300;
}

static const char *initialize(ModelData *m) {
    m->real[VR_X] = m->real[VR_X0];
    return NULL;
}

static const char *do_step(ModelData *m, fmi2Real h) {
    m->real[VR_X] += h * m->real[VR_K] * m->real[VR_X];
    if (fabs(m->real[VR_X]) > m->real[VR_X_MAX]) {
        return "the state x exceeds x_max";
    }
    return NULL;
}

const Model MODEL = {N_REAL, 0, 0, 0, set_start_values, initialize, do_step};
