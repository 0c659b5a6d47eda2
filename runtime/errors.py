"""A run that broke down: a state went non-finite (too stiff for the step, or a broken parameter)."""


class SimulationError(RuntimeError):
    pass
