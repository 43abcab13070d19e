"""The F1 help: TR-10's "Instructions for using the graphs", in short, and the keys."""

HELP_MARKDOWN = """\
# Using the work area

Estes TR-10's *instructions for using the graphs*, in short. The work area
fills in every step as you type; each step names the figure the report reads.

1. **Gather the data.** The body tube (its frontal area), the rocket's weight
   without motor (from the catalogue or a scale), the motor's loaded weight and
   propellant weight (from the catalogue: picking a motor fills them in; type
   your own to override). W_I = empty weight + motor weight.
2. **Drag form factor C_DA** = C_D × πd²/4, Figure 2 for standard Estes tubes.
   Type C_DA yourself if you read or measured it.
3. **Thrusting β** = (W_I − ½W_p) / C_DA. At another launch site the report's
   density factor K joins C_DA: β = W / (C_DA·K).
4. **Burnout altitude S_B and velocity V_B** from the motor's graphs
   (Figures 2A–10B), here from the report's equations (A1) and (A2).
5. **Coasting β** = (W_I − W_p) / C_DA: all the propellant is gone.
6. **Coasting altitude S_C** from Figure 11A.
7. **Apogee** = burnout altitude + coasting altitude.
8. **Coasting time t_c** from Figure 11B: check that the motor's delay is close
   to t_c, so the parachute comes out near apogee. The work area names the delay
   to use instead and the altitude at ejection.

**Clusters** of N identical motors: the charts are read with W_I = W_actual / N;
β_t = (W_actual − N·½W_p)/C_DA and β_c = (W_actual − N·W_p)/C_DA.

**Two or three stages**: each upper stage starts at the burnout velocity of the
stage below; the dropped stages take their motors and airframes with them.

## Practice mode (F5)

The results are left blank, like the report's work-area pages. Type each
step's value and press Enter (or Check): the mark allows the report's chart-
reading precision. Show gives that one answer; later answers stay hidden.

## Keys

| key | does |
|---|---|
| Tab / Shift+Tab | next / previous field |
| Enter | open a list, check an answer |
| Ctrl+S | save (asks for a name the first time) |
| F2 | save as |
| Ctrl+O | open a worksheet |
| Ctrl+N | new worksheet (the report's sample problem) |
| F4 | units: the report's (oz, in, ft) or metric (g, mm, m) |
| F5 | practice mode on / off |
| F6 | light / dark theme |
| F7 | the report's figure for the step you are in, with this rocket's reading |
| F8 | the flight profile: altitude, velocity, acceleration, drag against time |
| F9 | the experiments of Appendix II and the trade studies |
| Ctrl+P | command palette: actions and the report's examples |
| F1 | this help |
| Ctrl+Q | quit |
"""
