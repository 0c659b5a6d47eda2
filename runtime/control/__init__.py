"""Control laws as units beside the model: each law is one object (law.py's `Law`) holding its symbol groups
(gains k, references ref, internal states xc, each from a quantity table of its own), its scenario keys, the gain
rules that place k from the frame, the commands it follows, and its CasADi law built from the model's named groups.

This package is part of the contract the generator and the runtime share (with spec/): derive emits a law's C from
it, the runtime plans a flight with it. It imports CasADi only inside the builders, and never SymPy.
Bundled: `paper` (the paper's cascade), `px4` (PX4's multicopter cascade), `geometric` (Lee, Leok and McClamroch's
SE(3) controller) and `lqr` (LQR about hover with integral action); a user's law is a Python file (user.py)."""
