"""Runs a pytest suite for ctest: run_pytest.py MODULE_DIR SOURCE_DIR BUILD_DIR [TESTS], TESTS the folder of the
tests (default tests/python, the Python module's suite; tests/report: the report's).

pytest's exit code 5 ("no tests collected") is a failure here, not a pass: a suite that finds nothing has tested
nothing. Without pytest the test is skipped (exit code 77, ctest's SKIP_RETURN_CODE), never passed.
"""
import os
import sys

SKIP = 77


def main():
    module_dir, source_dir, build_dir = sys.argv[1:4]
    # No __pycache__ in the source tree, from this process or the scripts the tests start.
    sys.dont_write_bytecode = True
    os.environ["PYTHONDONTWRITEBYTECODE"] = "1"
    try:
        import pytest
    except ImportError:
        print(f"pytest is not installed for {sys.executable} (apt-get install python3-pytest): skipping")
        return SKIP
    sys.path.insert(0, module_dir)
    os.environ["PYTHONPATH"] = module_dir + os.pathsep + os.environ.get("PYTHONPATH", "")
    os.environ["OMPL_DIRT_SOURCE_DIR"] = source_dir
    os.environ["OMPL_DIRT_BUILD_DIR"] = build_dir
    os.environ["MPLBACKEND"] = "Agg"
    tests = sys.argv[4] if len(sys.argv) > 4 else os.path.join(source_dir, "tests", "python")
    code = pytest.main(["-q", "-p", "no:cacheprovider", tests])
    if code == pytest.ExitCode.NO_TESTS_COLLECTED:
        print(f"pytest collected no tests in {tests}")
        return 1
    return int(code)


if __name__ == "__main__":
    sys.exit(main())
