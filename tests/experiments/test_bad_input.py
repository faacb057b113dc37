"""Bad input everywhere: every subcommand rejects invalid parameters with one line on stderr
naming the parameter, exit status 2, no traceback and no output; numerically hard but valid
input gives an answer or a clear refusal, never NaN or a hang.

Hypothesis drives the argument parsing (flags, ``--params`` files, counts, angles, radii)
with random and adversarial values; an independent oracle says which inputs are valid.
Invalid inputs go through :func:`experiments.cli.main` (they fail before any computation);
valid ones only through the parsing layer, so the tests stay fast.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from experiments.cli import build_parser, main, params_from_args
from reach.params import GameParams

FIELDS = ("r_T", "rho_T", "rho_A", "nu", "omega_A", "omega_D")
PAPER = GameParams.paper().as_dict()
PARAM_COMMANDS = (["analyze"], ["check"], ["simulate"], ["montecarlo"], ["sweep", "nu=0.5"])

SETTINGS = settings(derandomize=True, max_examples=60, deadline=None, database=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture])


def run(argv):
    """main(argv) -> (status, stdout, stderr), or the exception main let through."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main([str(a) for a in argv])
    return rc, out.getvalue(), err.getvalue()


def assert_rejected(argv, *names):
    """Exit 2, nothing on stdout, one line on stderr naming one of ``names``."""
    rc, out, err = run(argv)
    assert rc == 2, (argv, rc, err)
    assert out == "", (argv, out)
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("dubins-defense: error: "), (argv, err)
    assert "Traceback" not in err
    assert any(n in lines[0] for n in names), (argv, names, lines[0])
    return lines[0]


def flag(name: str) -> str:
    return "--" + name.replace("_", "-")


def spellings(name: str) -> tuple[str, str]:
    """How a message may name the parameter: the field or the flag."""
    return (name, flag(name))


def float_text_valid(text: str) -> float | None:
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def params_oracle(values: dict) -> str | None:
    """The first violated condition's parameter, or None (values over the paper's).

    Conditions in the order GameParams checks them: each field in turn (finite, > 0; an
    integer too large for a float is not finite), then nu < 1, then rho_A < rho_T.
    """
    full = {**PAPER, **values}
    for k in FIELDS:
        v = full[k]
        if isinstance(v, int) and abs(v) > 1e308:
            return k
        if not (math.isfinite(float(v)) and float(v) > 0):
            return k
    if not full["nu"] < 1:
        return "nu"
    if not full["rho_A"] < full["rho_T"]:
        return "rho_A"
    return None


# ------------------------------------------------------------------------------ flags

adversarial_text = st.sampled_from([
    "nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e400", "-1e400", "0", "-0", "-0.0",
    "-1", "-1e-3", "1e-400", "", " ", "abc", "0x10", "1,5", "1/2", "None", "True", "0.5.1",
    "--", "-", "1e", "٣", "½", "1_000",
])
float_text = st.one_of(
    adversarial_text,
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.floats(min_value=1e-6, max_value=1e6).map(repr),
    st.text(max_size=8),
)


@SETTINGS
@given(cmd=st.sampled_from(PARAM_COMMANDS), name=st.sampled_from(FIELDS), text=float_text,
       eq=st.booleans())
def test_param_flag_random_values(cmd, name, text, eq):
    argv = [*cmd, f"{flag(name)}={text}"] if eq else [*cmd, flag(name), text]
    v = float_text_valid(text)
    bad = "unparsable" if v is None else params_oracle({name: v})
    if bad is None:
        # valid: the parsing layer gives exactly these parameters
        p = params_from_args(build_parser().parse_args(argv))
        assert getattr(p, name) == v
        return
    if bad == "unparsable":
        assert_rejected(argv, *spellings(name))
    else:
        msg = assert_rejected(argv, *spellings(bad))
        if bad == "rho_A" and not (name == "rho_A" and not v > 0):
            assert "rho_T" in msg  # the violated condition is rho_A < rho_T, not rho_A > 0


@pytest.mark.parametrize("cmd", PARAM_COMMANDS, ids=lambda c: c[0])
@pytest.mark.parametrize(
    "args, names",
    [
        (["--nu", "1"], ("nu",)),
        (["--nu", "1.5"], ("nu",)),
        (["--nu", "0"], ("nu",)),
        (["--nu", "-0.5"], ("nu",)),
        (["--nu", "nan"], ("--nu",)),
        (["--r-T", "0"], ("r_T",)),
        (["--rho-T", "-1"], ("rho_T",)),
        (["--rho-A", "inf"], ("--rho-A",)),
        (["--omega-A", "0"], ("omega_A",)),
        (["--omega-D", "-inf"], ("--omega-D",)),
        (["--rho-A", "20"], ("rho_A",)),
        (["--rho-A", "25", "--rho-T", "5"], ("rho_A",)),
        (["--nu"], ("--nu",)),
    ],
)
def test_param_flag_table(cmd, args, names):
    assert_rejected([*cmd, *args], *names)


# ------------------------------------------------------------------------------ params file


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(v)


toml_values = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(min_value=1e-3, max_value=50.0),
    st.integers(min_value=-(10**30), max_value=10**30),
    st.just(10**400),
    st.booleans(),
    st.text(alphabet="abc xyz019.-", max_size=5),
    st.lists(st.floats(min_value=0, max_value=1), max_size=2),
)
toml_keys = st.one_of(st.sampled_from(FIELDS),
                      st.from_regex(r"[A-Za-z][A-Za-z0-9_-]{0,8}", fullmatch=True))


@SETTINGS
@given(cmd=st.sampled_from(PARAM_COMMANDS),
       data=st.dictionaries(toml_keys, toml_values, max_size=4))
def test_params_file_random_contents(tmp_path, cmd, data):
    f = tmp_path / "p.toml"
    f.write_text("".join(f"{k} = {_toml_value(v)}\n" for k, v in data.items()))
    argv = [*cmd, "--params", f]
    # oracle: types first, then unknown keys, then the parameter conditions
    wrong_type = [k for k, v in data.items()
                  if isinstance(v, bool) or not isinstance(v, int | float)]
    unknown = [k for k in data if k not in FIELDS]
    if wrong_type:
        msg = assert_rejected(argv, "must be a number")
        assert any(f"--params: {k} must be a number" in msg for k in wrong_type), msg
    elif unknown:
        msg = assert_rejected(argv, "unknown key")
        assert all(k in msg for k in unknown), msg
    elif (bad := params_oracle(data)) is not None:
        msg = assert_rejected(argv, *spellings(bad))
        assert msg.split("error: ", 1)[1].startswith(bad), msg
    else:
        p = params_from_args(build_parser().parse_args([str(a) for a in argv]))
        assert p == GameParams.from_mapping({k: float(v) for k, v in data.items()})


@pytest.mark.parametrize(
    "content, names",
    [
        (b"nu = [1,", ("not valid TOML",)),
        (b"nu = 0.5\nfoo = 1\n", ("foo",)),
        (b"nu = nan\n", ("nu",)),
        (b'nu = "0.5"\n', ("nu",)),
        (b"nu = true\n", ("nu",)),
        (b"[game]\nnu = 0.5\n", ("game",)),
        (b"r_T = 1" + b"0" * 400 + b"\n", ("r_T",)),
        (b"\xff\xfe\x00nu = 1", ("UTF-8",)),
        (b"rho_A = 20\n", ("rho_A",)),
        (b"nu = 0.5\nnu = 0.6\n", ("not valid TOML",)),
    ],
    ids=["malformed", "unknown-key", "nan", "string", "bool", "table", "huge-int", "binary",
         "rho_A>=rho_T", "duplicate"],
)
def test_params_file_table(tmp_path, content, names):
    f = tmp_path / "p.toml"
    f.write_bytes(content)
    for cmd in (["analyze"], ["check"]):
        assert_rejected([*cmd, "--params", f], *names)


def test_params_file_unreadable(tmp_path):
    assert_rejected(["check", "--params", tmp_path / "missing.toml"], "--params", "cannot read")
    assert_rejected(["analyze", "--params", tmp_path], "--params", "cannot read")  # a directory
    f = tmp_path / "locked.toml"
    f.write_text("nu = 0.5\n")
    f.chmod(0)
    try:
        if os.access(f, os.R_OK):  # running as root: the permission is not enforced
            pytest.skip("file permissions are not enforced for this user")
        assert_rejected(["check", "--params", f], "cannot read")
    finally:
        f.chmod(0o644)


# ------------------------------------------------------------------------------ other args

int_text = st.one_of(st.integers(min_value=-5, max_value=10**6).map(str),
                     st.sampled_from(["1.5", "1e3", "", "abc", "nan", "0x3", "-0"]),
                     st.text(max_size=4))


def int_text_valid(text: str) -> int | None:
    try:
        v = int(text)
    except ValueError:
        return None
    return v if v >= 1 else None


@SETTINGS
@given(cmd=st.sampled_from([("montecarlo", "--trials"), ("montecarlo", "--arrivals"),
                            ("montecarlo", "--workers"), ("simulate", "--n"),
                            ("validate", "--n")]),
       text=int_text)
def test_counts_below_one_or_not_integers(cmd, text):
    argv = [cmd[0], f"{cmd[1]}={text}"]
    v = int_text_valid(text)
    if v is None:
        assert_rejected(argv, cmd[1])
    else:
        assert getattr(build_parser().parse_args(argv), cmd[1].lstrip("-")) == v


@SETTINGS
@given(st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=1, max_size=4))
def test_arrival_angles_must_be_finite(angles):
    argv = ["simulate", "--arrivals", *(repr(a) for a in angles)]
    if not all(math.isfinite(a) for a in angles):
        assert_rejected(argv, "--arrivals")
        return
    assert build_parser().parse_args(argv).arrivals == angles


@SETTINGS
@given(st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.floats(1e-200, 1e200)))
def test_path_radius(radius):
    argv = ["path", "0", "0", "0", "1", "1", f"--radius={radius!r}", "--json"]
    if not (math.isfinite(radius) and radius > 0):
        assert_rejected(argv, "--radius")
        return
    if not math.sqrt(2) / radius < 1e150:
        assert_rejected(argv, "turning radii")
        return
    rc, out, err = run(argv)
    assert rc == 0 and err == ""
    data = json.loads(out)
    assert math.isfinite(data["length"]) and data["length"] >= 0


@pytest.mark.parametrize(
    "argv, names",
    [
        (["path", "0", "0", "0", "1", "1", "--radius", "0"], ("--radius",)),
        (["path", "0", "0", "0", "1", "1", "--radius", "-1e-3"], ("--radius",)),
        (["path", "0", "0", "0", "1", "1"], ("--radius",)),
        (["path", "0", "0", "0", "1", "--radius", "1"], ("5 (point) or 6 (pose)",)),
        (["path", "0", "0", "nan", "1", "1", "--radius", "1"], ("coordinate",)),
        (["path", "0", "0", "0", "1e300", "1e300", "--radius", "1"], ("turning radii",)),
        (["path", "0", "0", "0", "1e200", "0", "0", "--radius", "1"], ("turning radii",)),
        (["simulate", "--arrivals", "nan"], ("--arrivals",)),
        (["simulate", "--arrivals", "1", "-inf"], ("--arrivals",)),
        (["montecarlo", "--trials", "0"], ("--trials",)),
        (["montecarlo", "--arrivals", "-2"], ("--arrivals",)),
        (["nosuch"], ("COMMAND",)),
        ([], ("COMMAND",)),
    ],
)
def test_other_arguments_table(argv, names):
    assert_rejected(argv, *names)


def test_path_accepts_negative_scientific_coordinates():
    rc, out, _ = run(["path", "0", "0", "0", "-1e1", "-2.5e-1", "--radius", "1", "--json"])
    assert rc == 0 and json.loads(out)["length"] > 10


def test_path_co_located_start_and_goal():
    for argv in (["path", "0", "0", "0", "0", "0"], ["path", "0", "0", "0", "0", "0", "0"]):
        rc, out, _ = run([*argv, "--radius", "1", "--json"])
        assert rc == 0 and json.loads(out)["length"] == 0.0


@pytest.mark.parametrize("cmd", [["simulate", "--plot"], ["montecarlo", "--plot"]],
                         ids=lambda c: c[0])
def test_no_output_file_on_invalid_input(tmp_path, cmd):
    target = tmp_path / "out.png"
    assert_rejected([cmd[0], "--nu", "2", cmd[1], target], "nu")
    assert list(tmp_path.iterdir()) == []


# ------------------------------------------------------------------------------ hard but valid

HARD = [
    {"nu": 0.999},
    {"omega_A": 1e-3},
    {"omega_A": 1e3},
    {"omega_D": 1e-3},
    {"omega_D": 1e3},
    {"r_T": 1e-3},
    {"rho_A": 1e-6},  # intruder and defender (almost) co-located at the engagement
    {"nu": 1e-3},
]


@contextlib.contextmanager
def time_limit(seconds: int):
    """Fail (instead of hanging) when the block runs longer than ``seconds``."""

    def handler(signum, frame):
        raise TimeoutError(f"did not finish within {seconds} s")

    old = signal.signal(signal.SIGALRM, handler)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def _no_nan(obj):
    """json.dumps refuses NaN and inf: the result holds only finite numbers or null."""
    json.dumps(obj, allow_nan=False)


@pytest.mark.parametrize("change", HARD, ids=lambda c: ",".join(f"{k}={v}" for k, v in c.items()))
def test_analyze_hard_input_answers_or_refuses(change):
    from experiments.present import analysis_to_json
    from reach.game.analysis import analyze
    from reach.sets.dominance import ResolutionError

    p = GameParams.paper().replace(**change)
    with time_limit(120):
        try:
            a = analyze(p)
        except ResolutionError as exc:
            assert "grid" in str(exc)
            return
    _no_nan(analysis_to_json(a))


@pytest.mark.parametrize("change", [{"nu": 0.999}, {"omega_A": 1e3}, {"r_T": 1e-3},
                                    {"rho_A": 1e-6}],
                         ids=lambda c: ",".join(f"{k}={v}" for k, v in c.items()))
def test_check_hard_input_answers_or_says_undefined(change):
    from experiments.present import check_to_json
    from reach.game.assumptions import SearchOptions, check_assumptions

    p = GameParams.paper().replace(**change)
    with time_limit(120):
        rep = check_assumptions(p, search=SearchOptions(n_shapes=6, n_refine=1, max_evals=6,
                                                        n_verify=2))
    _no_nan(check_to_json(rep))
    for c in rep.checks:
        if c.holds is None:
            assert c.note.startswith("undefined: "), c
        else:
            assert c.margin is not None and math.isfinite(c.margin), c
            assert (c.margin > 0) == c.holds or abs(c.margin) < 1e-6, c


def _cli(*args, timeout=120):
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    return subprocess.run([sys.executable, "-m", "experiments.cli", *args], capture_output=True,
                          text=True, timeout=timeout, env=env,
                          cwd=Path(__file__).resolve().parents[2])


@pytest.mark.slow
def test_cli_refusal_is_one_line_exit_3():
    r = _cli("analyze", "--omega-A", "1e3")
    assert r.returncode == 3, r.stderr
    assert r.stdout == ""
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("dubins-defense: cannot compute: ")
    assert "grid" in lines[0]


@pytest.mark.slow
def test_cli_check_hard_input_json():
    r = _cli("check", "--nu", "0.999", "--json")
    assert r.returncode == 1, r.stderr
    data = json.loads(r.stdout)
    assert data["holds"] is False
    assert data["checks"]["reset_head_on"]["holds"] is None
    assert "undefined" in data["checks"]["reset_head_on"]["note"]
    assert data["checks"]["assumption2_as_stated"]["holds"] is False
