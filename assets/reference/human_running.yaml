# Published human running figures that `athletics inspect CACHE --gait --compare` prints beside
# the simulated runner's (docs/gait.md: how they were found, and what could not be found).
# Every number names its source; `note` says how it was obtained when it is not a number
# printed in the source (derived, approximated). Units: stance and flight s, step_frequency
# steps/s (two steps a stride), step_length m. Rows only for speeds with at least one number;
# 2.5 and 5 m/s have none yet (docs/gait.md).
sources:
  lieberman_2015: >-
    Lieberman, D. E., Warrener, A. G., Wang, J., Castillo, E. R. (2015). Effects of stride
    frequency and foot position at landing on braking force, hip torque, impact peak force and
    the metabolic cost of running in humans. Journal of Experimental Biology 218, 3406-3414,
    doi:10.1242/jeb.125500. Abstract: 14 runners at 3.0 m/s; mean metabolically optimal stride
    frequency 84.8 +- 3.6 strides/min.
  cavanagh_kram_1989: >-
    Cavanagh, P. R., Kram, R. (1989). Stride length in distance running: velocity, body
    dimensions, and added mass effects. Medicine and Science in Sports and Exercise 21(4),
    467-479 (PMID 2674599). Abstract: male recreational runners on a level treadmill at
    3.15-4.12 m/s; over that range stride frequency rose only 4 % while stride length rose 28 %.
  arellano_kram_2011: >-
    Arellano, C. J., Kram, R. (2011). The effects of step width and arm swing on energetic cost
    and lateral balance during running. Journal of Biomechanics 44(7), 1291-1295. Abstract: ten subjects at 3 m/s; the preferred step
    width lies below 15 % of leg length (running at 0 % and at 15-25 % of leg length both cost
    more than preferred).
  brindle_2014: >-
    Brindle, R. A., Milner, C. E., Zhang, S., Fitzhugh, E. C. (2014). Changing step width alters
    lower extremity biomechanics during running. Gait & Posture 39(1), 124-128. Mean preferred step width of the healthy runners 6 cm
    (as summarised in secondary sources; the paper itself was not available here).
speeds:
  - speed: 3.0
    step_frequency:
      value: 2.83
      source: lieberman_2015
      note: "derived: 2 x 84.8 strides/min / 60; the metabolically optimal, not the preferred, frequency"
    step_length:
      value: 1.06
      source: lieberman_2015
      note: "derived: 3.0 m/s / 2.83 steps/s"
    step_width:
      value: 0.06
      source: brindle_2014
      note: "the study's mean preferred width at its own (self-selected) speed, taken for 3 m/s; arellano_kram_2011 bounds the preferred width at 3 m/s below 15 % of leg length (about 0.13-0.14 m for a 0.9 m leg)"
  - speed: 4.0
    step_frequency:
      value: 2.95
      source: cavanagh_kram_1989
      note: "approximation: their +4 % over 3.15-4.12 m/s, linear in speed, applied to lieberman_2015's 2.83 at 3.0 m/s; no absolute value found"
    step_length:
      value: 1.36
      source: cavanagh_kram_1989
      note: "approximation: 4.0 m/s / 2.95 steps/s (the approximated frequency above)"
