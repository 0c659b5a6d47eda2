"""The C target: a config, a printer (CasADi's code generator for the kernels) and templates."""
