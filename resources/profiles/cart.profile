# SINS Studio dead-reckoning profile (key = value; '#' starts a comment)
name = cart
description = wheeled cart rolling at steady speed: kinematic rules off, 1 s moving-variance detector, |a| <= 2 m/s^2

# a_n0 of eq. 14: estimate_at_start | earth_enu | earth_ned | external
initial_specific_force = estimate_at_start

# static period at start averaged into a_n0, s
alignment_duration_s = 1

# trapezoidal (first order) | zero_order_hold
integration = trapezoidal

# longer steps are gaps, not integrated, s
max_step_s = 0.2

# no vertical motion: a_z, v_z, p_z forced to 0
constrain_vertical = true

# largest believable |a_n|, m/s^2
max_acc_m_s2 = 2

# above max_acc_m_s2: off | clip | reject
acc_limit_mode = clip

# off | kinematic_rules | detector | rules_or_detector
zupt_mode = detector

# a_n unchanged longer than this -> ZUPT, s (0 off)
acc_unchanged_duration_s = 0.5

# 'unchanged' band of a_n, m/s^2
acc_unchanged_threshold_m_s2 = 0.02

# v_n unchanged longer than this -> ZUPT, s (0 off)
vel_unchanged_duration_s = 2

# 'unchanged' band of v_n, m/s
vel_unchanged_threshold_m_s = 0.01

# acc_moving_variance | acc_magnitude | angular_rate_energy | glrt_shoe
detector_type = acc_moving_variance

# detector window W, samples
detector_window_samples = 200

# accelerometer noise std for T, m/s^2
detector_sigma_acc_m_s2 = 0.014

# gyro noise std for T, rad/s
detector_sigma_gyro_rad_s = 0.002

# gamma: stationary if T < gamma
detector_threshold = 3

# g used by acc_magnitude and glrt_shoe, m/s^2
detector_gravity_m_s2 = 0

# estimate and subtract the baseline shift of a_n
baseline_cancellation = true

# weight the old baseline keeps per second, (0,1)
baseline_forgetting_per_s = 0.3

# zero-velocity samples used only after this delay, s
baseline_guard_s = 0.1
