"""python -m benchmarks [calls|scenario|single_flight|laws|float_c|fmu|batch|fit|work_precision|all]"""

from __future__ import annotations

import sys

from benchmarks import batch, calls, fit, float_c, fmu, laws, machine, scenario, single_flight, work_precision


def main(argv: list[str]) -> int:
    which = argv[0] if argv else "all"
    sections = {
        "calls": calls.report,
        "scenario": scenario.report,
        "single_flight": single_flight.report,
        "laws": laws.report,
        "float_c": float_c.report,
        "fmu": fmu.report,
        "batch": batch.report,
        "fit": fit.report,
        "work_precision": work_precision.report,
    }
    for line in machine.describe():
        print(line, flush=True)
    for name, report in sections.items():
        if which in (name, "all"):
            for line in report():
                print(line, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
