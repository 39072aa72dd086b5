/* TypeMix: one parameter of every FMI 2.0 type (Real gain, Integer offset, Boolean enabled,
 * String label, Enumeration shape) and outputs of three types, so a master's --set of each
 * type and its result columns can be checked. With s(t) = 1 (constant), t (ramp) or t^2
 * (parabola) after shape:
 *   y = enabled ? gain s(t) + offset + 0.5 strlen(label) : 0,
 *   count = number of steps taken, label_length = strlen(label), active = enabled && y > 0. */
#include <string.h>

#include "model.h"

enum { VR_GAIN, VR_Y, N_REAL };
enum { VR_OFFSET, VR_SHAPE, VR_COUNT, VR_LABEL_LENGTH, N_INTEGER };
enum { VR_ENABLED, VR_ACTIVE, N_BOOLEAN };
enum { VR_LABEL, N_STRING };
enum { SHAPE_CONSTANT = 1, SHAPE_RAMP = 2, SHAPE_PARABOLA = 3 };

static void set_start_values(ModelData *m) {
    m->real[VR_GAIN] = 2.0;
    m->integer[VR_OFFSET] = 3;
    m->integer[VR_SHAPE] = SHAPE_RAMP;
    m->boolean[VR_ENABLED] = fmi2True;
    strcpy(m->string[VR_LABEL], "abc");
}

static const char *calculate(ModelData *m) {
    const fmi2Real t = m->time;
    fmi2Real s;
    switch (m->integer[VR_SHAPE]) {
    case SHAPE_CONSTANT:
        s = 1.0;
        break;
    case SHAPE_RAMP:
        s = t;
        break;
    case SHAPE_PARABOLA:
        s = t * t;
        break;
    default:
        return "shape must be 1 (constant), 2 (ramp) or 3 (parabola)";
    }
    const size_t length = strlen(m->string[VR_LABEL]);
    m->integer[VR_LABEL_LENGTH] = (fmi2Integer)length;
    m->real[VR_Y] = m->boolean[VR_ENABLED]
                        ? m->real[VR_GAIN] * s + m->integer[VR_OFFSET] + 0.5 * (fmi2Real)length
                        : 0.0;
    m->boolean[VR_ACTIVE] = m->boolean[VR_ENABLED] && m->real[VR_Y] > 0.0;
    return NULL;
}

static const char *initialize(ModelData *m) {
    m->integer[VR_COUNT] = 0;
    return calculate(m);
}

static const char *do_step(ModelData *m, fmi2Real h) {
    m->time += h;
    m->integer[VR_COUNT] += 1;
    return calculate(m);
}

const Model MODEL = {N_REAL, N_INTEGER, N_BOOLEAN, N_STRING, set_start_values, initialize, do_step};
