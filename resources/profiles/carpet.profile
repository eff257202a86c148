# SINS Studio dead-reckoning profile (key = value; '#' starts a comment)
name = carpet
description = swivel chair on carpet: wider 'unchanged' bands, shorter ZUPT delay, rules or moving-variance detector

# article (the article's DR on the AHRS attitude) | zupt_ins (foot-mounted INS)
navigator = article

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
max_acc_m_s2 = 1

# above max_acc_m_s2: off | clip | reject
acc_limit_mode = clip

# off | kinematic_rules | detector | rules_or_detector
zupt_mode = rules_or_detector

# a_n unchanged longer than this -> ZUPT, s (0 off)
acc_unchanged_duration_s = 0.4

# 'unchanged' band of a_n, m/s^2
acc_unchanged_threshold_m_s2 = 0.04

# v_n unchanged longer than this -> ZUPT, s (0 off)
vel_unchanged_duration_s = 2

# 'unchanged' band of v_n, m/s
vel_unchanged_threshold_m_s = 0.02

# acc_moving_variance (AMVD) | acc_magnitude | angular_rate_energy (ARED) | glrt_shoe (SHOE) | mbgtd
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

# given (the sigmas above) | first_still_window (measured on the first still run)
detector_noise_source = given

# still run the noise is measured on, samples
detector_noise_window_samples = 400

# measure the noise again on every later still run
detector_adaptive_noise = false

# zupt_ins: accelerometer white noise, m/s^2/sqrt(Hz)
ins_acc_noise_m_s2_rt_hz = 0.035

# zupt_ins: gyro white noise, rad/s/sqrt(Hz)
ins_gyro_noise_rad_s_rt_hz = 0.0006108652381980154

# zupt_ins: accelerometer bias 1-sigma at alignment
ins_initial_acc_bias_sigma_m_s2 = 0.05

# zupt_ins: gyro bias 1-sigma at alignment, rad/s
ins_initial_gyro_bias_sigma_rad_s = 0.008726646259971648

# zupt_ins: ZUPT velocity noise, m/s
ins_zupt_velocity_sigma_m_s = 0.01

# zupt_ins: zero angular rate update when the gyro is at rest
ins_zero_rate_update = true

# zupt_ins: rest if the rate energy is below (noise units)
ins_zero_rate_max_energy = 25

# zupt_ins: hold the heading over straight walking
ins_heading_drift_reduction = true

# zupt_ins: larger changes between stances are turns
ins_hdr_max_heading_change_rad = 0.03490658503988659

# zupt_ins: heading noise between stances, rad
ins_hdr_heading_sigma_rad = 0.05235987755982989

# zupt_ins: shortest still run trusted to align, s
ins_alignment_min_duration_s = 0.05

# zupt_ins: longest still window averaged, s
ins_alignment_max_duration_s = 0.5

# estimate and subtract the baseline shift of a_n
baseline_cancellation = true

# weight the old baseline keeps per second, (0,1)
baseline_forgetting_per_s = 0.3

# zero-velocity samples used only after this delay, s
baseline_guard_s = 0.1
