"""Runs generated code: loaders, controller, scenarios, plots."""
