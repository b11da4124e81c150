# Default rule options and profiles shipped with stabcheck.
#
# A user configuration (stabcheck.yaml, [tool.stabcheck] in pyproject.toml, or --config FILE)
# overrides these values key by key; every key it names must exist here, and every value must
# have the shape of the default (a number for a number, a list of the same length for a list).
#
# MIL-F-8785C (5 Nov 1980) tables: a list of three is [Level 1, Level 2, Level 3]; null means
# "no limit at this Level". Classes: I, II-L, II-C, III, IV; flight-phase Categories: A, B, C.
# Page numbers are those of MIL-F-8785C.

rules:
  # --- profile notes: the lecture notes, sections 1.4 and 1.5 ---
  phugoid-stable: {limit: 0.0}              # Re(lambda) < limit [1/s]
  short-period-stable: {limit: 0.0}         # Re(lambda) < limit [1/s]
  short-period-period: {limit: 1.25}        # damped period >= limit [s] (PIO)
  dutch-roll-not-divergent: {limit: 0.0}    # Re(lambda) <= limit [1/s]
  dutch-roll-period: {limit: 1.25}          # damped period >= limit [s]
  roll-damping: {limit: 0.0}                # lp < limit [-]
  roll-subsidence-stable: {limit: 0.0}      # roll root < limit [1/s]
  spiral-time-to-double: {limit: 20.0}      # time to double >= limit [s]

  # --- profile mil-f-8785c ---
  mil-phugoid:                              # section 3.2.1.2, p. 12
    min-damping-ratio: [0.04, 0.0]          # Levels 1 and 2 [-]
    min-time-to-double: 55.0                # Level 3 [s]
    aperiodic-min-time-to-double: 6.0       # section 3.2.1.1, p. 11: aperiodic (split-phugoid) divergence, Level 3 [s]

  mil-short-period-damping:                 # section 3.2.2.1.2, Table IV, p. 13
    min-damping-ratio: {A: [0.35, 0.25, 0.15], B: [0.30, 0.20, 0.15], C: [0.35, 0.25, 0.15]}
    max-damping-ratio: {A: [1.30, 2.00, null], B: [2.00, 2.00, null], C: [1.30, 2.00, null]}

  mil-short-period-frequency:               # section 3.2.2.1.1, Figures 1-3, pp. 14-16
    # CAP = omega_nsp^2 / (n/alpha) [1/(g s^2)], the sloped lines of the figures
    min-cap: {A: [0.28, 0.16, 0.16], B: [0.085, 0.038, 0.038], C: [0.16, 0.096, 0.096]}
    max-cap: {A: [3.6, 10.0, null], B: [3.6, 10.0, null], C: [3.6, 10.0, null]}
    # frequency floors [rad/s]; Category C values read off Figure 3 (about +/-3 %)
    min-frequency:
      A: {I: [1.0, 0.6, 0.0], II-L: [1.0, 0.6, 0.0], II-C: [1.0, 0.6, 0.0], III: [1.0, 0.6, 0.0], IV: [1.0, 0.6, 0.0]}
      B: {I: [0.0, 0.0, 0.0], II-L: [0.0, 0.0, 0.0], II-C: [0.0, 0.0, 0.0], III: [0.0, 0.0, 0.0], IV: [0.0, 0.0, 0.0]}
      C: {I: [0.87, 0.6, 0.6], II-L: [0.7, 0.4, 0.0], II-C: [0.87, 0.6, 0.6], III: [0.7, 0.4, 0.0], IV: [0.87, 0.6, 0.6]}
    # n/alpha minimums [g/rad]; Category C values read off Figure 3
    min-n-alpha:
      A: {I: [0.0, 0.0, 0.0], II-L: [0.0, 0.0, 0.0], II-C: [0.0, 0.0, 0.0], III: [0.0, 0.0, 0.0], IV: [0.0, 0.0, 0.0]}
      B: {I: [0.0, 0.0, 0.0], II-L: [0.0, 0.0, 0.0], II-C: [0.0, 0.0, 0.0], III: [0.0, 0.0, 0.0], IV: [0.0, 0.0, 0.0]}
      C: {I: [2.7, 1.7, 0.0], II-L: [2.0, 1.0, 0.0], II-C: [2.7, 1.7, 0.0], III: [2.0, 1.0, 0.0], IV: [2.7, 1.7, 0.0]}

  mil-dutch-roll:                           # section 3.3.1.1, Table VI, p. 22
    min-damping-ratio:                      # zeta_d [-]
      A: {I: [0.19, 0.02, 0.0], II-L: [0.19, 0.02, 0.0], II-C: [0.19, 0.02, 0.0], III: [0.19, 0.02, 0.0], IV: [0.19, 0.02, 0.0]}
      B: {I: [0.08, 0.02, 0.0], II-L: [0.08, 0.02, 0.0], II-C: [0.08, 0.02, 0.0], III: [0.08, 0.02, 0.0], IV: [0.08, 0.02, 0.0]}
      C: {I: [0.08, 0.02, 0.0], II-L: [0.08, 0.02, 0.0], II-C: [0.08, 0.02, 0.0], III: [0.08, 0.02, 0.0], IV: [0.08, 0.02, 0.0]}
    min-damping-frequency:                  # zeta_d omega_nd [rad/s]; Level 3 has none (0)
      A: {I: [0.35, 0.05, 0.0], II-L: [0.35, 0.05, 0.0], II-C: [0.35, 0.05, 0.0], III: [0.35, 0.05, 0.0], IV: [0.35, 0.05, 0.0]}
      B: {I: [0.15, 0.05, 0.0], II-L: [0.15, 0.05, 0.0], II-C: [0.15, 0.05, 0.0], III: [0.15, 0.05, 0.0], IV: [0.15, 0.05, 0.0]}
      C: {I: [0.15, 0.05, 0.0], II-L: [0.10, 0.05, 0.0], II-C: [0.15, 0.05, 0.0], III: [0.10, 0.05, 0.0], IV: [0.15, 0.05, 0.0]}
    min-frequency:                          # omega_nd [rad/s]
      A: {I: [1.0, 0.4, 0.4], II-L: [0.4, 0.4, 0.4], II-C: [0.4, 0.4, 0.4], III: [0.4, 0.4, 0.4], IV: [1.0, 0.4, 0.4]}
      B: {I: [0.4, 0.4, 0.4], II-L: [0.4, 0.4, 0.4], II-C: [0.4, 0.4, 0.4], III: [0.4, 0.4, 0.4], IV: [0.4, 0.4, 0.4]}
      C: {I: [1.0, 0.4, 0.4], II-L: [0.4, 0.4, 0.4], II-C: [1.0, 0.4, 0.4], III: [0.4, 0.4, 0.4], IV: [1.0, 0.4, 0.4]}
    roll-coupling-threshold: 20.0           # omega_nd^2 |phi/beta|_d above which zeta_d omega_nd rises [(rad/s)^2]
    roll-coupling-increment: [0.014, 0.009, 0.005]   # rise per unit above the threshold [s]
    class-iii-max-required-damping-ratio: 0.7        # footnote *: the most zeta_d required of Class III [-]

  mil-roll-mode:                            # section 3.3.1.2, Table VII, p. 23
    max-time-constant:                      # tau_R [s]
      A: {I: [1.0, 1.4, 10.0], II-L: [1.4, 3.0, 10.0], II-C: [1.4, 3.0, 10.0], III: [1.4, 3.0, 10.0], IV: [1.0, 1.4, 10.0]}
      B: {I: [1.4, 3.0, 10.0], II-L: [1.4, 3.0, 10.0], II-C: [1.4, 3.0, 10.0], III: [1.4, 3.0, 10.0], IV: [1.4, 3.0, 10.0]}
      C: {I: [1.0, 1.4, 10.0], II-L: [1.4, 3.0, 10.0], II-C: [1.0, 1.4, 10.0], III: [1.4, 3.0, 10.0], IV: [1.0, 1.4, 10.0]}

  mil-spiral:                               # section 3.3.1.3, Table VIII, p. 23
    min-time-to-double: {A: [12.0, 8.0, 4.0], B: [20.0, 8.0, 4.0], C: [12.0, 8.0, 4.0]}   # [s]

  mil-roll-spiral:                          # section 3.3.1.4, p. 23
    permitted: {A: false, B: true, C: true}
    min-damping-frequency: [0.5, 0.3, 0.15]  # zeta_RS omega_nRS must exceed these [rad/s]

  mil-roll-performance:                     # section 3.3.4, pp. 26-30; steps the surface named aileron
    bank-angle:                             # Table IXa, p. 27 (Classes I, II-L, II-C): the bank-angle change [deg]
      A: {I: 60.0, II-L: 45.0, II-C: 45.0}
      B: {I: 60.0, II-L: 45.0, II-C: 45.0}
      C: {I: 30.0, II-L: 30.0, II-C: 25.0}
    max-time:                               # the time to achieve it, Levels 1, 2, 3 [s]
      A: {I: [1.3, 1.7, 2.6], II-L: [1.4, 1.9, 2.8], II-C: [1.4, 1.9, 2.8]}
      B: {I: [1.7, 2.5, 3.4], II-L: [1.9, 2.8, 3.8], II-C: [1.9, 2.8, 3.8]}
      C: {I: [1.3, 1.8, 2.6], II-L: [1.8, 2.5, 3.6], II-C: [1.0, 1.5, 2.0]}
    class-iv-bank-angle:                    # Table IXb, p. 28 (Class IV): [deg] by Category and speed range
      A: {VL: 30.0, L: 30.0, M: 90.0, H: 50.0}
      B: {VL: 90.0, L: 90.0, M: 90.0, H: 90.0}
      C: {VL: 30.0, L: 30.0, M: 30.0, H: 30.0}
    class-iv-max-time:                      # Levels 1, 2, 3 [s]
      A: {VL: [1.1, 1.6, 2.6], L: [1.1, 1.5, 2.0], M: [1.3, 1.7, 2.6], H: [1.1, 1.3, 2.6]}
      B: {VL: [2.0, 2.8, 3.7], L: [1.7, 2.5, 3.4], M: [1.7, 2.5, 3.4], H: [1.7, 2.5, 3.4]}
      C: {VL: [1.1, 1.3, 2.0], L: [1.1, 1.3, 2.0], M: [1.1, 1.3, 2.0], H: [1.1, 1.3, 2.0]}
    class-iv-speed-ranges:                  # p. 27: VL < Vmin + 20 kt <= L < 1.4 Vmin; 1.4 Vo_min <= M < 0.7 Vmax <= H
      low-offset-kt: 20.0                   #   (Level 1: Vo_min, Vo_max; Levels 2, 3: Vmin, Vmax in their place)
      medium-factor: 1.4
      high-factor: 0.7
    class-iii-bank-angle: 30.0              # Table IXf, p. 30 (Class III) [deg]
    class-iii-max-time:                     # Levels 1, 2, 3 [s] by Category and speed range
      A: {L: [1.8, 2.4, 3.0], M: [1.5, 2.0, 3.0], H: [2.0, 2.5, 3.0]}
      B: {L: [2.3, 3.9, 5.0], M: [2.0, 3.3, 5.0], H: [2.3, 3.9, 5.0]}
      C: {L: [2.5, 4.0, 6.0], M: [2.5, 4.0, 6.0], H: [2.5, 4.0, 6.0]}
    class-iii-speed-ranges:                 # p. 30: Vo_min <= L < 1.8 Vmin <= M < 0.7 Vmax <= H <= Vo_max
      medium-factor: 1.8
      high-factor: 0.7

  mil-roll-rate-oscillation:                # section 3.3.2.2, p. 24
    min-ratio: {A: [0.60, 0.25, null], B: [0.25, 0.0, null], C: [0.60, 0.25, null]}   # p at the first minimum / p at the first peak [-]
    bank-angle: 90.0                        # the aileron step held until the bank angle has changed this much [deg]

  mil-sideslip-excursion:                   # section 3.3.2.4, p. 24
    max-adverse: {A: [6.0, 15.0, null], B: [10.0, 15.0, null], C: [10.0, 15.0, null]}   # delta beta / k [deg]
    max-proverse: {A: [2.0, 4.0, null], B: [3.0, 4.0, null], C: [3.0, 4.0, null]}      # delta beta / k [deg]
    min-window: 2.0                         # the excursion within 2 s ...
    dutch-roll-periods: 0.5                 # ... or half a Dutch-roll period, whichever is greater

  # --- profiles cs-25 and cs-23: 14 CFR 25.181 and 23.181 (before Amendment 23-64), eCFR text ---
  cs-short-period-damping:                  # 25.181(a), 23.181(a): "heavily damped" has no number in the rule:
    min-damping-ratio: 0.30                 # zeta_sp >= [-]; stand-in: MIL-F-8785C Table IV, Level 1 Cat. B, p. 13
  cs-25-dutch-roll-damping:                 # 25.181(b): "positively damped"
    min-damping-ratio: 0.0                  # zeta_d > [-]
  cs-23-dutch-roll-damping:                 # 23.181(b): "damped to 1/10 amplitude in 7 cycles below 18,000 feet
    amplitude-ratio: 0.1                    #   and 13 cycles from 18,000 feet": zeta_d >= ln(1/r)/sqrt((2 pi N)^2 + ln(1/r)^2)
    cycles-below: 7                         # N below altitude-ft (zeta_d >= 0.0523)
    cycles-above: 13                        # N at or above altitude-ft (zeta_d >= 0.0282)
    altitude-ft: 18000.0                    # [ft], standard-atmosphere altitude of the condition
  cs-23-rate-of-roll:                       # 23.157: "from a steady 30° banked turn through an angle of 60°"
    bank-angle-change: 60.0                 # [deg]
    takeoff: false                          # true: (a) takeoff; false: (b) approach (the shorter time)
    weight-lb: 6000.0                       # "6,000 pounds or less" [lb]
    takeoff-time: 5.0                       # (a) within 5 s [s]
    takeoff-offset-lb: 500.0                # above: (W + 500) / 1,300 s,
    takeoff-divisor-lb: 1300.0
    takeoff-max-time: 10.0                  #   at most 10 s
    approach-time: 4.0                      # (b) within 4 s [s]
    approach-offset-lb: 2800.0              # above: (W + 2,800) / 2,200 s,
    approach-divisor-lb: 2200.0
    approach-max-time: 7.0                  #   at most 7 s
  # static-stability proxies (a linear model has no stick forces; not the certification text)
  static-margin: {limit: 0.05}              # Kn = -Cma/CLa >= limit [-]; 0.05: a margin commonly used in design
  weathercock-stability: {limit: 0.0}       # Cnb > limit [1/rad], stability axes
  dihedral-effect: {limit: 0.0}             # Clb < limit [1/rad], stability axes

profiles:
  notes:
    - phugoid-stable
    - short-period-stable
    - short-period-period
    - dutch-roll-not-divergent
    - dutch-roll-period
    - roll-damping
    - roll-subsidence-stable
    - spiral-time-to-double
  mil-f-8785c:
    - mil-phugoid
    - mil-short-period-damping
    - mil-short-period-frequency
    - mil-dutch-roll
    - mil-roll-mode
    - mil-spiral
    - mil-roll-spiral
    - mil-roll-performance                  # needs control surfaces: omitted for a condition without any
    - mil-roll-rate-oscillation             # needs control surfaces: omitted for a condition without any
    - mil-sideslip-excursion                # needs control surfaces: omitted for a condition without any
  cs-25:
    - cs-short-period-damping
    - cs-25-dutch-roll-damping
    - static-margin
    - weathercock-stability
    - dihedral-effect
  cs-23:
    - cs-short-period-damping
    - cs-23-dutch-roll-damping
    - cs-23-rate-of-roll                    # needs control surfaces: omitted for a condition without any
    - static-margin
    - weathercock-stability
    - dihedral-effect
