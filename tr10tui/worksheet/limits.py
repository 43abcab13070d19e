"""The worksheet's input limits, the flier's check limits and the report's standard site:
the one place to read them.

The checks (:mod:`tr10tui.worksheet.checks`), the studies and the workbook read
them from here, so a limit cannot drift between the form and a study.  The
standard site is still defined in :mod:`tr10tui.worksheet.model` (the form's
defaults), which owns it until it imports it from here.
"""

from tr10tui.worksheet.model import STANDARD_ALTITUDE_FT, STANDARD_TEMPERATURE_F

__all__ = [
    "DEFAULT_MOTOR_DATA",
    "DEFAULT_ROD_LENGTH_FT",
    "MAX_DELAY_S",
    "MAX_MOTORS_PER_STAGE",
    "MAX_NAME_CHARS",
    "MAX_NOTE_CHARS",
    "MAX_STAGES",
    "MAX_TITLE_CHARS",
    "MAX_V2_DRAG_FPS",
    "MIN_ROD_SPEED_FPS",
    "MIN_THRUST_TO_WEIGHT",
    "MOTOR_DATA_SETS",
    "NAR_MAX_IMPULSE_NS",
    "NAR_MAX_LIFT_OFF_G",
    "NAR_MAX_PROPELLANT_G",
    "ROD_RANGE_FT",
    "SITE_RANGE_FT",
    "STANDARD_ALTITUDE_FT",
    "STANDARD_TEMPERATURE_F",
    "TEMPERATURE_RANGE_F",
]

#: TR-10's method covers up to three stages ("Second and later stages").
MAX_STAGES = 3
#: The longest ejection delay the checks accept [s]: model rocket motors are made with up
#: to 10 s or so and adjustable reloads set to 18; a timer past a minute is no delay.
MAX_DELAY_S = 60.0
#: The most motors a stage's cluster may have.
MAX_MOTORS_PER_STAGE = 12
#: Launch-site altitudes the checks accept [ft]: the Dead Sea shore to just
#: below the ISA tropopause (36,089 ft), where the density law holds.
SITE_RANGE_FT = (-1500.0, 36000.0)
#: Launch temperatures the checks accept [°F].
TEMPERATURE_RANGE_F = (-60.0, 130.0)
#: The report's standard conditions, sea level and 59 °F (σ = 1): STANDARD_ALTITUDE_FT,
#: STANDARD_TEMPERATURE_F (imported above).

#: The motor data sets a worksheet's top-level ``motor_data`` key selects (docs/model.md §5.7):
#: "current", today's motors from the bundled thrust-curve library (the default), and
#: "report", the figures TR-10's chart pages print (the 1970s motors).
MOTOR_DATA_SETS = ("current", "report")
#: What a worksheet without ``motor_data`` flies.
DEFAULT_MOTOR_DATA = "current"

# -- the flier's checks (tr10tui.worksheet.flier_checks): warnings, never refusals -------

#: Launch-rod length when ``[site] rod_length_ft`` is left out [ft]: the common
#: 3-foot, 1/8-inch rod of Estes launch pads.
DEFAULT_ROD_LENGTH_FT = 3.0
#: Rod lengths the checks accept [ft] (more than 0, up to a 20-foot rail).
ROD_RANGE_FT = (0.0, 20.0)
#: Least speed leaving the rod [ft/s] (30 mph = 44 ft/s: the speed at which model
#: rocket fins are commonly taken to steer; rockets slower than this weathercock).
MIN_ROD_SPEED_FPS = 44.0
#: Least lift-off thrust-to-weight ratio, N·T / lift-off weight [unitless] (the usual 5:1
#: rule for model rockets).
MIN_THRUST_TO_WEIGHT = 5.0
#: Highest speed for the report's V² drag law [ft/s]: TR-10 Appendix I, assumption 2,
#: drag ∝ V² is "quite reasonable up to 700 ft/sec" (docs/model.md §2.1).
MAX_V2_DRAG_FPS = 700.0
#: The NAR Model Rocket Safety Code, "Size": a model rocket "will not weigh more than
#: 1,500 grams (53 ounces) at liftoff and will not contain more than 125 grams (4.4
#: ounces) of propellant or 320 N-sec (71.9 pound-seconds) of total impulse."
NAR_MAX_LIFT_OFF_G = 1500.0
NAR_MAX_PROPELLANT_G = 125.0
NAR_MAX_IMPULSE_NS = 320.0

# The longest texts a worksheet file may hold (tr10tui.worksheet.schema refuses longer ones).
#: Longest title [characters].
MAX_TITLE_CHARS = 1_000
#: Longest name: a motor, a maker, a body tube, a setting's choice [characters].
MAX_NAME_CHARS = 200
#: Longest note of a measured flight [characters].
MAX_NOTE_CHARS = 2_000
