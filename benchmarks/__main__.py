"""python -m benchmarks [calls|scenario|work_precision|all]"""

from __future__ import annotations

import sys

from benchmarks import calls, scenario, work_precision


def main(argv: list[str]) -> int:
    which = argv[0] if argv else "all"
    sections = {"calls": calls.report, "scenario": scenario.report, "work_precision": work_precision.report}
    for name, report in sections.items():
        if which in (name, "all"):
            for line in report():
                print(line, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
