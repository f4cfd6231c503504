"""The FMUs under test (conftest's `model`, `stator` and `usm_drive`) against the committed
golden records tests/golden/<model>.txt.gz, bit for bit: every output and
local in both interfaces, output and directional derivatives, FMU state
round trips, input derivatives, a discarded step and the statuses of the
error paths (pack/golden.py says what the records hold and how the baseline
is regenerated when a change of results is deliberate).

Rebuild-independent: the records are made here, from whichever FMUs the
session tests, and compared with the files; a failure prints, per case, the
first record that differs.
"""
import pytest

import golden

MODELS = ["USMContact", "USMStator", "USMDrive"]
# the conftest fixture of each
FIXTURES = {"USMContact": "model", "USMStator": "stator", "USMDrive": "usm_drive"}


@pytest.fixture(scope="module")
def records(request):
    """{model: the records of the FMU under test}, made once per module."""
    made = {}

    def get(name):
        if name not in made:
            fmu = request.getfixturevalue(FIXTURES[name])
            assert fmu.md.modelName == name
            made[name] = golden.record_all(fmu).lines
        return made[name]
    return get


def baseline(name):
    return golden.read_records(golden.baseline_paths(name)[0])


@pytest.mark.parametrize("name", MODELS)
def test_records_equal_the_baseline(records, name):
    recorded_on = golden.read_header(golden.baseline_paths(name)[0]).get("platform")
    if recorded_on != golden.platform_tag():
        pytest.skip(f"the baseline was recorded on {recorded_on}, this is "
                    f"{golden.platform_tag()}: another libm may round differently (compare "
                    "two builds here with pack/golden.py FMU OUT instead)")
    got = records(name)
    diffs = golden.first_differences(baseline(name), got)
    assert not diffs, (f"{len(diffs)} case(s) of {name} moved from tests/golden "
                       "(first differing record each):\n" + "\n".join(diffs))


@pytest.mark.parametrize("name", MODELS)
def test_a_restored_fmu_state_repeats_the_run(records, name):
    """After fmi2SetFMUstate back to a saved point, and after the state is
    serialised and deserialised into a fresh instance, the steps repeat the
    first continuation bit for bit (in both interfaces, every case).

    Until forged states were refused (docs/reliability.md, "FMU states") the
    deserialised records were held to the baseline only: USMContact's held
    steady state (cs ideal) continued with E_n off in its last bits
    (-8.053260788326957e-17 J, deserialised -8.053260788326241e-17), its held
    powers cached at the carrier phase of the step that filled the cache; they
    are now evaluated at theta = 0."""
    first = {}
    again = {"restored": {}, "deserialized": {}}
    for line in records(name):
        fmu, iface, case, step, what, values = line.split(" ", 5)
        if what == "vars":
            first[(iface, case, step)] = values
        elif what in again:
            again[what][(iface, case, step)] = values
    for what, got in again.items():
        assert got, f"no {what} records"
        moved = [key for key, values in got.items() if first.get(key) != values]
        assert not moved, f"{len(moved)} {what} steps differ from the first run: {moved[:5]}"


def test_the_comparison_sees_one_changed_digit():
    """first_differences reports a record with one hex digit changed, in its
    case only, and a record missing at the end of a case."""
    lines = baseline("USMContact")
    i = next(k for k, line in enumerate(lines) if " avg 5 vars " in line)
    head, last = lines[i].rsplit(" ", 1)
    digit = "1" if last[-1] != "1" else "2"
    changed = lines[:i] + [f"{head} {last[:-1]}{digit}"] + lines[i + 1:]
    diffs = golden.first_differences(lines, changed)
    assert len(diffs) == 1 and diffs[0].startswith("USMContact cs avg: record "), diffs
    assert golden.first_differences(lines, lines[:-1])
    assert golden.first_differences(lines, lines) == []
