"""The validated inputs of a command, built once from its parsed options (:func:`build`).

Each option is checked once, here or by the value object it builds (:class:`~rinslib.schemes.
Scheme` through :func:`rinslib.catalogue.resolve_scheme`, :class:`~rinslib.turntable.
Turntable`, :class:`~rinslib.sensors.SensorErrors`); a constructor's
:class:`~rinslib.validation.InputError` is renamed to the option the user typed. Coercion of
names, files and inline JSON to objects happens here and nowhere else; the commands then pass
the objects (SI inside) to their study. Bad values raise ``ValueError`` naming the option,
which :func:`rinslib.cli.main` turns into one ``error: ...`` line and exit status 2.
"""
from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass

from ..earth import DEFAULT_SITE, Site
from ..units import DAY, MINUTE
from ..validation import (InputError, nonnegative_integer, positive_integer,
                          positive_number)
from .output import check_out, short


OPTIONS = {"turntable rate (deg/s)": "--rate-dps (turntable rate, deg/s)",
           "turntable rate": "--rate-dps (turntable rate)",
           "turntable acceleration (deg/s^2)": "--accel-dps2 (turntable acceleration, deg/s^2)",
           "turntable dwell (s)": "--dwell-s (dwell per position, s)",
           "turntable angular acceleration": "--accel-dps2 (turntable acceleration, in rad/s^2)",
           "IMU rate (Hz)": "--imu-rate",
           "turntable rate for the IMU rate": "--rate-dps (or a higher --imu-rate)", "alignment time (min)": "--align-min",
           "alignment time (minutes)": "--minutes", "runs": "--runs",
           "experiments": "--experiments", "sample": "--sample", "rerank": "--rerank",
           "dt": "--dt", "hours": "--hours", "metric": "--metric", "source": "--error",
           "option": "--option", "preset": "--preset", "timing": "--timing"}
"""The library's input names -> the options that give them (:func:`named`)."""


def named(exc: ValueError, options: dict = OPTIONS, given=()) -> str:
    """The message of ``exc``, an :class:`~rinslib.validation.InputError` of an input in
    ``options`` naming its option instead (of two, the one the user typed, ``given``)."""
    if isinstance(exc, InputError) and exc.what == "turntable rate for the IMU rate":
        option = "--imu-rate" if "--imu-rate" in given and "--rate-dps" not in given else \
            "--rate-dps"
        return f"{option} (turntable rate against the IMU rate) {exc.problem}"
    if isinstance(exc, InputError) and exc.what in options:
        return f"{options[exc.what]} {exc.problem}"
    return str(exc)


@contextmanager
def renamed(options: dict):
    """Inside: an :class:`~rinslib.validation.InputError` of ``options`` names its option."""
    try:
        yield
    except InputError as exc:
        if exc.what not in options:
            raise
        raise ValueError(named(exc, options)) from None


@dataclass(frozen=True)
class Inputs:
    """The validated inputs of one command (SI; None: the command has no such option)."""

    scheme: object = None
    starts: tuple | None = None
    turntable: object = None
    errors: object = None
    errors_option: str = "--imu default"
    errors_name: str = "default"
    site: Site = DEFAULT_SITE
    hours: float | None = None
    imu_rate: float | None = None
    minutes: float | None = None
    seed: int = 0
    runs: int | None = None
    out: str | None = None
    force: bool = False
    start_given: bool = False
    axis_given: bool = False

    def scheme_fields(self, scheme=None) -> dict:
        """``start`` / ``inner_axis`` of a record: when given or not the default (1, y)."""
        scheme = scheme or self.scheme
        out = {}
        if self.start_given or scheme.start != 1:
            out["start"] = int(scheme.start)
        if self.axis_given or scheme.inner_axis != "y":
            out["inner_axis"] = scheme.inner_axis
        return out

    @contextmanager
    def blamed(self):
        """A model's overflow ``ValueError`` (too large sensor errors) names the sensor option."""
        from ..validation import ResourceLimitError

        try:
            yield
        except (ValueError, ArithmeticError) as exc:
            text = str(exc)
            if isinstance(exc, InputError) and exc.what == "sensor errors":
                raise ValueError(f"{self.errors_option}: these sensor errors {exc.problem}") from None
            if type(exc).__name__ == "LinAlgError" or isinstance(exc, ArithmeticError) or \
                    "did not converge" in text or "truth value" in text:
                raise ValueError(f"{self.errors_option}: the model has no finite solution for "
                                 "these sensor errors (too large)") from None
            sensor = any(w in text for w in ("gyro_", "accel_", "arw", "vrw"))
            if (isinstance(exc, ResourceLimitError) or text.startswith("--")
                    or not ("overflow" in text or (sensor and ("finite" in text
                                                               or "too large" in text)))):
                raise
            raise ValueError(f"{self.errors_option}: {text}") from None


def scheme_of(value, reading: str = "base", option: str = "--scheme"):
    """The :class:`~rinslib.schemes.Scheme` of a ``--scheme`` value (name, CSV or sequence)."""
    from ..catalogue import resolve_scheme
    from ..schemes import MAX_FILE_MOVES

    if isinstance(value, str) and len(value) > 8 * MAX_FILE_MOVES:
        raise ValueError(f"{option} {short(value)!r}: {len(value)} characters, longer than any "
                         f"sequence of at most {MAX_FILE_MOVES} moves")
    try:
        scheme = resolve_scheme(value, reading)
    except ValueError as exc:
        raise ValueError(f"{option} {short(value)!r}: {exc}") from None
    if len(scheme.moves) > MAX_FILE_MOVES:
        raise ValueError(f"{option} {short(value)!r}: {len(scheme.moves)} moves, more than the "
                         f"{MAX_FILE_MOVES} the command line takes")
    return scheme


def _starts(value, scheme, allow_all: bool):
    """The positions of ``--start`` for ``scheme``: None, ``(K,)`` or every one (``all``)."""
    if value is None:
        return None
    n = len(scheme.moves)
    text = str(value).strip()
    if text.lower() == "all":
        if not allow_all:
            raise ValueError("--start all: this command takes one start position K (1.."
                             f"{n}); run it once per position")
        return tuple(range(1, n + 1))
    try:
        k = int(text, 10)
    except ValueError:
        forms = f"a whole number 1..{n}" + (" or 'all'" if allow_all else "")
        raise ValueError(f"--start must be {forms}, got {short(value)!r}") from None
    if not 1 <= k <= n:
        raise ValueError(f"--start {k} is out of range: scheme {scheme.name!r} has {n} "
                         f"positions, so K is 1..{n}")
    return (k,)


def _scheme(args, allow_all: bool, default: str | None):
    """``(scheme with --inner-axis and one --start K, every start for --start all)``."""
    scheme = scheme_of(default if args.scheme is None else args.scheme, args.reading)
    axis = getattr(args, "inner_axis", None)
    if axis is not None:
        try:
            scheme = scheme.with_inner_axis(axis)
        except ValueError as exc:
            raise ValueError(f"--inner-axis {axis}: {exc}") from None
    starts = _starts(getattr(args, "start", None), scheme, allow_all)
    if starts is not None and len(starts) == 1:
        return scheme.with_start(starts[0]), None
    return scheme, starts


def _errors(args, default: str):
    """``(SensorErrors, option as given, record name)`` of ``--imu`` / ``--preset``."""
    from ..sensors import PRESETS, SensorErrors

    preset, imu = args.preset, args.imu
    if preset is not None:
        if preset not in PRESETS:
            raise ValueError(f"--preset {short(preset)!r}: unknown sensor-error preset; known: "
                             f"{', '.join(PRESETS)}")
        return SensorErrors.from_preset(preset), f"--preset {short(preset)}", preset
    source = default if imu is None else imu
    try:
        errors = SensorErrors.coerce(source)
    except ValueError as exc:
        raise ValueError(f"--imu {short(imu)}: {exc}") from None
    return errors, f"--imu {short(source)}", source if source in PRESETS else "custom"


def _seed(value) -> int:
    seed = nonnegative_integer(value, "--seed")
    if seed >= 2**128:
        raise ValueError(f"--seed must be below 2**128, got {seed}")
    return seed


DEFAULT_ALIGN_MIN = 15.0
"""The alignment before a run without ``--align-min`` (min): the paper's."""
HOURS_MOST = (1e5, "--hours must be at most 1e5 (about 11 years), got {value!r}")
"""The longest run (h) and the message of a longer one (``value``: as given, ``hours``: float)."""


def _hours(value, most) -> float:
    hours = positive_number(value, "--hours")
    if hours > most[0]:
        raise ValueError(most[1].format(value=value, hours=hours))
    return hours


def _imu_rate(value, most: str, even: bool) -> float:
    rate = positive_number(value, "--imu-rate")
    if rate > float(most):
        raise ValueError(f"--imu-rate must be at most {most} Hz, got {value!r}")
    if even and abs(rate - 2 * round(rate / 2)) > 1e-9 * rate:
        raise ValueError(f"--imu-rate {value!r}: the 1 s filter step must be an even "
                         "number of IMU samples (an even rate in Hz, e.g. 100 or 200)")
    return rate


def _alignment_minutes(value) -> float:
    """``--minutes`` of ``align``: positive, at most a day, whole seconds, at least 2 s."""
    minutes = positive_number(value, "--minutes")
    if minutes > DAY / MINUTE:
        raise ValueError(f"--minutes must be at most 1440 (one day), got {value!r}")
    if abs(minutes * 60.0 - round(minutes * 60.0)) > 1e-9 * max(1.0, minutes * 60.0):
        raise ValueError(f"--minutes {value!r}: the alignment takes whole seconds (its "
                         "filter runs at 1 s), e.g. 15 or 0.5")
    if minutes * 60.0 < 2.0:
        raise ValueError(f"--minutes {value!r} is too short: at least 2 s (one coarse, "
                         "one filter second)")
    return minutes


def build(args, errors: str = "default", hours_most=HOURS_MOST, imu_rate_most: str = "1e6",
          even_imu_rate: bool = False, allow_all: bool = False,
          scheme: str | None = None) -> Inputs:
    """The :class:`Inputs` of the options present in ``args``, each checked once.

    ``errors`` is the sensor-error preset without ``--imu``/``--preset``, ``scheme`` the
    scheme without ``--scheme``; ``allow_all`` accepts ``--start all``; ``hours_most`` is
    as :data:`HOURS_MOST`.
    """
    from ..turntable import Turntable

    has = vars(args)
    given = {}
    if "out" in has:
        given["out"] = check_out(args.out, args.force)
    for name, option in (("runs", "--runs"), ("experiments", "--experiments")):
        if name in has:
            given["runs"] = positive_integer(has[name], option)
    if "seed" in has:
        given["seed"] = _seed(args.seed)
    if "hours" in has:
        given["hours"] = _hours(args.hours, hours_most)
    if "align_min" in has:
        own = args.align_min is not None
        minutes = given["minutes"] = (positive_number(args.align_min, "--align-min") if own
                                      else DEFAULT_ALIGN_MIN)
        if "hours" in given and minutes > 60.0 * given["hours"]:
            if own:
                raise ValueError(f"--align-min {minutes:g}: the alignment is longer than the "
                                 f"run (--hours {given['hours']:g})")
            raise ValueError(f"--hours {given['hours']:g}: the run is shorter than the "
                             f"{minutes:g} min alignment before it (give a shorter --align-min)")
    if "minutes" in has:
        given["minutes"] = _alignment_minutes(args.minutes)
    if "imu_rate" in has:
        given["imu_rate"] = _imu_rate(args.imu_rate, imu_rate_most, even_imu_rate)
    if "scheme" in has:
        given["scheme"], given["starts"] = _scheme(args, allow_all, scheme)
        given["start_given"] = has.get("start") is not None
        given["axis_given"] = has.get("inner_axis") is not None
    if "rate_dps" in has:
        given["turntable"] = Turntable.from_degrees(args.rate_dps, has.get("accel_dps2", 10.0),
                                                    args.dwell_s)
    if "imu" in has:
        given["errors"], given["errors_option"], given["errors_name"] = _errors(args, errors)
    return Inputs(force=bool(has.get("force")), **given)
