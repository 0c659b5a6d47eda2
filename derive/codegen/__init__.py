"""Code generation: SymPy model → CasADi functions → C sources, manifest and `.casadi` files."""
