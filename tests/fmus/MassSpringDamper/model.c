/* MassSpringDamper: m x'' + c x' + k x = F(t), F an input. Each communication step takes
 * n_sub substeps of semi-implicit (symplectic) Euler with the input held constant. x and v
 * have no direct feedthrough from F. */
#include "model.h"

enum { VR_X, VR_V, VR_F, VR_M, VR_C, VR_K, VR_X0, VR_V0, N_REAL };
enum { VR_N_SUB, N_INTEGER };

static void set_start_values(ModelData *m) {
    m->real[VR_X] = 0.0;
    m->real[VR_V] = 0.0;
    m->real[VR_F] = 0.0;
    m->real[VR_M] = 1.0;
    m->real[VR_C] = 0.4;
    m->real[VR_K] = 4.0;
    m->real[VR_X0] = 0.1;
    m->real[VR_V0] = 0.0;
    m->integer[VR_N_SUB] = 10;
}

static const char *initialize(ModelData *m) {
    if (!(m->real[VR_M] > 0.0)) {
        return "the mass m must be positive";
    }
    if (m->integer[VR_N_SUB] < 1) {
        return "n_sub must be at least 1";
    }
    m->real[VR_X] = m->real[VR_X0];
    m->real[VR_V] = m->real[VR_V0];
    return NULL;
}

static const char *do_step(ModelData *m, fmi2Real h) {
    const fmi2Real dt = h / m->integer[VR_N_SUB];
    for (fmi2Integer i = 0; i < m->integer[VR_N_SUB]; i++) {
        const fmi2Real a =
            (m->real[VR_F] - m->real[VR_C] * m->real[VR_V] - m->real[VR_K] * m->real[VR_X]) /
            m->real[VR_M];
        m->real[VR_V] += dt * a;
        m->real[VR_X] += dt * m->real[VR_V];
    }
    return NULL;
}

const Model MODEL = {N_REAL, N_INTEGER, 0, 0, set_start_values, initialize, do_step};
