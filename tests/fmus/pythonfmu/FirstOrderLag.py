"""FirstOrderLag: tau dy/dt = gain u - y with an input u, one explicit Euler step per
communication step. Exported as an FMI 2.0 Co-Simulation FMU by pythonfmu (a tool other than
ours), so the master is tested on an FMU whose binary it has never seen:

    python -m pythonfmu build -f tests/fmus/pythonfmu/FirstOrderLag.py -d OUT_DIR
"""

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real


class FirstOrderLag(Fmi2Slave):
    author = "railbridge tests"
    description = "tau dy/dt = gain u - y, explicit Euler per communication step"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.tau = 0.5
        self.gain = 2.0
        self.y0 = 0.25
        self.u = 0.0
        self.y = 0.0
        self.steps = 0
        fixed = Fmi2Variability.fixed
        self.register_variable(Real("tau", causality=Fmi2Causality.parameter, variability=fixed))
        self.register_variable(Real("gain", causality=Fmi2Causality.parameter, variability=fixed))
        self.register_variable(Real("y0", causality=Fmi2Causality.parameter, variability=fixed))
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("y", causality=Fmi2Causality.output))
        discrete = Fmi2Variability.discrete
        self.register_variable(Integer("steps", causality=Fmi2Causality.output, variability=discrete))

    def exit_initialization_mode(self):
        self.y = self.y0

    def do_step(self, current_time, step_size):
        self.y += step_size * (self.gain * self.u - self.y) / self.tau
        self.steps += 1
        return True
