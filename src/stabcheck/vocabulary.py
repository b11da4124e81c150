"""The names stabcheck speaks in, defined once and imported everywhere else.

Mode names and their motions and labels, derivative keys (of the equations and
of each derivative block of the file), the MIL-F-8785C aircraft Classes,
flight-phase Categories and Levels, axes, unit systems, profile and output-format
names. Nothing here computes; everything is a plain tuple or dict so that the
command line can offer choices without importing numpy.

The words of the code, one meaning each
---------------------------------------
- a **check** is one rule's verdict on one condition (rules.base.Check: passed True, False or None, value,
  limit, margin, message); to *check* a file is to load, analyse and judge it (api.check, engine.check_file);
  io's ``Checker`` validates the file's keys, which is loading, not checking.
- a check **fails** (``passed`` False, rules.base.FAIL): the design breaks a rule, exit 1.
- an **input error** (io.aircraft_file.InputError; ``FileResult.error``, the JSON's ``error``) is a file that
  could not be checked: file, line, key and what was expected, exit 2. ``errors`` is never a list of checks.
- a **failure** (physics.failure.Failure: ``kind``, ``detail``; ``StackAnalysis.failure(i)``,
  ``ConditionResult.failure``) is a condition whose analysis produced nothing to judge: its equations cannot
  be solved (``singular`` mass matrix, ``no-convergence`` of the eigenvalues) or a result is ``not-finite``.
  A file condition with a failure is an input error (exit 2); a grid point with one is a *failed point*
  (``PointResult.problem`` holds ``str(failure)``). ``failed`` arrays (``StackResult.failed``) mark these rows,
  never failing checks. (JUnit's ``<failure>`` element is JUnit's word for a failing check.)
- the asymptotic **error** of a mode (``AsymptoticResult.error``, the JSON's ``asymptotic.error``) is the
  relative distance of the notes' root from the exact one: a number, not a fault.

References
----------
docs/physics.md §1.1 (equations), §1.6 and docs/output.md §4.2 (mode keys), docs/file-format.md §2 and §2.1
(file keys); MIL-F-8785C (1980) sections 1.3 (Classes), 1.4 (Categories), 1.5 (Levels).
"""

from __future__ import annotations

# --- motions and modes ------------------------------------------------------------------------------------------
LONGITUDINAL = "longitudinal"
LATERAL = "lateral"
MOTIONS = (LONGITUDINAL, LATERAL)

PHUGOID = "phugoid"
SHORT_PERIOD = "short_period"
DUTCH_ROLL = "dutch_roll"
ROLL_SUBSIDENCE = "roll_subsidence"
SPIRAL = "spiral"
THIRD_OSCILLATORY = "third_oscillatory"
ROLL_SPIRAL = "roll_spiral"

LONGITUDINAL_MODES = (PHUGOID, SHORT_PERIOD)
LATERAL_MODES = (DUTCH_ROLL, ROLL_SUBSIDENCE, SPIRAL)
MODE_NAMES = LONGITUDINAL_MODES + LATERAL_MODES
# Coupled modes the identification may find (docs/physics.md §1.6 and docs/output.md §4.2), and the two modes each
# replaces.
EXTRA_MODE_NAMES = (THIRD_OSCILLATORY, ROLL_SPIRAL)
COUPLED = {
    frozenset((PHUGOID, SHORT_PERIOD)): THIRD_OSCILLATORY,
    frozenset((ROLL_SUBSIDENCE, SPIRAL)): ROLL_SPIRAL,
}
ALL_MODE_NAMES = MODE_NAMES + EXTRA_MODE_NAMES
# The identification word of a mode (docs/physics.md §1.6 and docs/output.md §4.2: ``modes.X.identification``).
IDENTIFICATION_WORDS = (
    "normal",
    "split",
    "overdamped",
    "third-oscillatory",
    "divergent",
    "roll-spiral",
    "near-repeated",
    "unidentified",
)
UNIDENTIFIED = IDENTIFICATION_WORDS[-1]  # a root no mode takes (pictures, tables)

MOTION_OF = {
    PHUGOID: LONGITUDINAL,
    SHORT_PERIOD: LONGITUDINAL,
    THIRD_OSCILLATORY: LONGITUDINAL,
    DUTCH_ROLL: LATERAL,
    ROLL_SUBSIDENCE: LATERAL,
    SPIRAL: LATERAL,
    ROLL_SPIRAL: LATERAL,
}
MODES_OF = {LONGITUDINAL: LONGITUDINAL_MODES, LATERAL: LATERAL_MODES}
LABEL = {
    PHUGOID: "phugoid",
    SHORT_PERIOD: "short period",
    DUTCH_ROLL: "Dutch roll",
    ROLL_SUBSIDENCE: "roll subsidence",
    SPIRAL: "spiral",
    THIRD_OSCILLATORY: "third oscillatory",
    ROLL_SPIRAL: "roll–spiral",
}
ASCII_LABEL = {name: label.replace("–", "-") for name, label in LABEL.items()}  # pictures and HTML: "roll-spiral"
# The short names a terminal too narrow for LABEL shows (docs/output.md §4.3), as the envelope table's headers do.
SHORT_LABEL = {
    PHUGOID: "ph",
    SHORT_PERIOD: "sp",
    DUTCH_ROLL: "dr",
    ROLL_SUBSIDENCE: "roll",
    SPIRAL: "spiral",
    THIRD_OSCILLATORY: "3rd osc",
    ROLL_SPIRAL: "roll–spiral",
}

# --- states of the two 4x4 systems (docs/physics.md §1.1) ----------------------------------------------------------
LONGITUDINAL_STATE = ("u", "w", "q", "theta")
LATERAL_STATE = ("v", "p", "r", "phi")
STATE_OF = {LONGITUDINAL: LONGITUDINAL_STATE, LATERAL: LATERAL_STATE}

# --- derivative keys ---------------------------------------------------------------------------------------------
# Dimensional derivatives the equations use, in the file's axes (docs/physics.md §1.1).
LONGITUDINAL_KEYS = (
    "Xu",
    "Xw",
    "Xq",
    "Xudot",
    "Xwdot",
    "Zu",
    "Zw",
    "Zq",
    "Zudot",
    "Zwdot",
    "Mu",
    "Mw",
    "Mq",
    "Mudot",
    "Mwdot",
)
LATERAL_KEYS = ("Yv", "Yp", "Yr", "Lv", "Lp", "Lr", "Nv", "Np", "Nr")

# Keys of each derivative block of the file (docs/file-format.md §2.1): per motion (required, optional), and other keys.
DERIVATIVES = "derivatives"
CONCISE = "concise"
COEFFICIENTS = "coefficients"
BLOCKS = (DERIVATIVES, CONCISE, COEFFICIENTS)
_LON = (("Xu", "Xw", "Zu", "Zw", "Mw", "Mq"), ("Xq", "Zq", "Mu", "Xwdot", "Zwdot", "Mwdot"))
_LAT = (("Yv", "Lv", "Lp", "Lr", "Nv", "Np", "Nr"), ("Yp", "Yr"))
SIDESLIP_FORMS = {"Ybeta": "Yv", "Lbeta": "Lv", "Nbeta": "Nv"}
BLOCK_KEYS = {
    DERIVATIVES: ((_LON[0], _LON[1] + ("Xudot", "Zudot", "Mudot")), _LAT, ()),
    CONCISE: (_LON, _LAT, ("primed", *SIDESLIP_FORMS)),
    COEFFICIENTS: (
        (("CD", "CLa", "CDa", "Cma", "Cmq"), ("CLq", "CLadot", "Cmadot", "CLu", "CDu", "Cmu", "CTu")),
        (("CYb", "Clb", "Cnb", "Clp", "Clr", "Cnp", "Cnr"), ("CYp", "CYr")),
        (),
    ),
}

# Keys of a control surface in a ``controls`` block (docs/file-format.md §10), per derivative block: (longitudinal,
# lateral); the dimensional keys the equations use are those of ``derivatives``. Besides them: the limits.
CONTROL = "controls"
CONTROL_KEYS = {
    DERIVATIVES: (("Xd", "Zd", "Md"), ("Yd", "Ld", "Nd")),
    CONCISE: (("Xd", "Zd", "Md"), ("Yd", "Ld", "Nd")),
    COEFFICIENTS: (("CLd", "CDd", "Cmd"), ("CYd", "Cld", "Cnd")),
}
CONTROL_LONGITUDINAL_KEYS, CONTROL_LATERAL_KEYS = CONTROL_KEYS[DERIVATIVES]
CONTROL_LIMIT_KEYS = ("max", "rate", "actuator")
ACTUATOR_KEYS = ("lag", "delay")

# --- the file ---------------------------------------------------------------------------------------------------
FORMAT_VERSIONS = (1,)
UNITS = ("SI", "imperial")
AXES = ("stability", "body")
# MIL-F-8785C's speeds (§1.4, Table IXb p. 27, IXf p. 30): the service envelope's Vmin and Vmax, the operational
# envelope's Vo_min and Vo_max, in the file's speed units (docs/file-format.md §2).
SPEED_KEYS = ("Vmin", "Vo_min", "Vo_max", "Vmax")
TOP_KEYS = (
    "stabcheck",
    "aircraft",
    "source",
    "units",
    "class",
    *SPEED_KEYS,
    "reference",
    "mass",
    "controls",
    "conditions",
)
REFERENCE_KEYS = ("S", "c", "b")
MASS_KEYS = ("m", "W", "A", "B", "C", "E", "avl")
CONDITION_KEYS = (
    "name",
    "V",
    "rho",
    "altitude",
    "axes",
    "alpha0",
    "gamma0",
    "CL",
    "g",
    "mass",
    *BLOCKS,
    "category",
    "CLa",
    "sweep",
    "uncertainty",
    "avl",
    "controls",
)
# A condition's ``avl`` names an AVL .st file, a mass block's ``avl`` an AVL .mass file (docs/file-format.md §8).

# --- flying-qualities grading (MIL-F-8785C) ----------------------------------------------------------------------
CLASSES = ("I", "II-L", "II-C", "III", "IV")
CATEGORIES = ("A", "B", "C")
LEVELS = (1, 2, 3)
WORSE_THAN_3 = 4

# --- profiles and output formats ------------------------------------------------------------------------------------
NOTES = "notes"
MIL_F_8785C = "mil-f-8785c"
CS_25 = "cs-25"
CS_23 = "cs-23"
PROFILES = (NOTES, MIL_F_8785C, CS_25, CS_23)
DEFAULT_PROFILE = NOTES
FORMATS = ("table", "json", "github", "junit", "html", "csv", "parquet")
# --- pictures (docs/output.md §7): `stabcheck plot --kind`, `stabcheck map --format` ----------------------------------
PICTURE_KINDS = ("poles", "cap", "dutch-roll", "response", "shapes")
PICTURE_SUFFIXES = (".png", ".svg", ".pdf")
MAP_FORMATS = ("png", "svg", "pdf", "json")
