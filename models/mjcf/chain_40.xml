<mujoco model="chain_40">
  <compiler angle="radian" />
  <option timestep="8.333333333333333e-05" gravity="0 0 0" integrator="RK4">
    <flag contact="disable" damper="disable" autoreset="disable" />
  </option>
  <worldbody>
    <body name="square_0_0" pos="0.0 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_0_x" type="slide" axis="1 0 0" />
      <site name="square_0_0_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_0_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_0_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_0_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_1" pos="0.010000200122162396 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_1_x" type="slide" axis="1 0 0" />
      <joint name="square_0_1_rz" />
      <site name="square_0_1_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_1_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_1_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_1_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_2" pos="0.02000040024432479 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_2_x" type="slide" axis="1 0 0" />
      <joint name="square_0_2_rz" />
      <site name="square_0_2_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_2_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_2_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_2_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_3" pos="0.030000600366487187 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_3_x" type="slide" axis="1 0 0" />
      <joint name="square_0_3_rz" />
      <site name="square_0_3_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_3_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_3_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_3_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_4" pos="0.04000080048864958 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_4_x" type="slide" axis="1 0 0" />
      <joint name="square_0_4_rz" />
      <site name="square_0_4_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_4_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_4_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_4_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_5" pos="0.050001000610811974 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_5_x" type="slide" axis="1 0 0" />
      <joint name="square_0_5_rz" />
      <site name="square_0_5_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_5_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_5_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_5_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_6" pos="0.06000120073297437 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_6_x" type="slide" axis="1 0 0" />
      <joint name="square_0_6_rz" />
      <site name="square_0_6_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_6_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_6_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_6_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_7" pos="0.07000140085513677 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_7_x" type="slide" axis="1 0 0" />
      <joint name="square_0_7_rz" />
      <site name="square_0_7_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_7_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_7_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_7_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_8" pos="0.08000160097729916 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_8_x" type="slide" axis="1 0 0" />
      <joint name="square_0_8_rz" />
      <site name="square_0_8_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_8_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_8_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_8_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_9" pos="0.09000180109946156 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_9_x" type="slide" axis="1 0 0" />
      <joint name="square_0_9_rz" />
      <site name="square_0_9_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_9_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_9_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_9_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_10" pos="0.10000200122162395 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_10_x" type="slide" axis="1 0 0" />
      <joint name="square_0_10_rz" />
      <site name="square_0_10_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_10_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_10_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_10_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_11" pos="0.11000220134378635 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_11_x" type="slide" axis="1 0 0" />
      <joint name="square_0_11_rz" />
      <site name="square_0_11_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_11_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_11_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_11_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_12" pos="0.12000240146594875 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_12_x" type="slide" axis="1 0 0" />
      <joint name="square_0_12_rz" />
      <site name="square_0_12_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_12_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_12_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_12_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_13" pos="0.13000260158811114 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_13_x" type="slide" axis="1 0 0" />
      <joint name="square_0_13_rz" />
      <site name="square_0_13_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_13_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_13_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_13_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_14" pos="0.14000280171027354 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_14_x" type="slide" axis="1 0 0" />
      <joint name="square_0_14_rz" />
      <site name="square_0_14_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_14_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_14_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_14_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_15" pos="0.15000300183243592 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_15_x" type="slide" axis="1 0 0" />
      <joint name="square_0_15_rz" />
      <site name="square_0_15_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_15_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_15_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_15_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_16" pos="0.16000320195459833 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_16_x" type="slide" axis="1 0 0" />
      <joint name="square_0_16_rz" />
      <site name="square_0_16_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_16_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_16_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_16_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_17" pos="0.17000340207676073 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_17_x" type="slide" axis="1 0 0" />
      <joint name="square_0_17_rz" />
      <site name="square_0_17_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_17_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_17_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_17_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_18" pos="0.1800036021989231 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_18_x" type="slide" axis="1 0 0" />
      <joint name="square_0_18_rz" />
      <site name="square_0_18_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_18_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_18_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_18_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_19" pos="0.19000380232108552 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_19_x" type="slide" axis="1 0 0" />
      <joint name="square_0_19_rz" />
      <site name="square_0_19_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_19_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_19_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_19_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_20" pos="0.2000040024432479 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_20_x" type="slide" axis="1 0 0" />
      <joint name="square_0_20_rz" />
      <site name="square_0_20_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_20_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_20_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_20_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_21" pos="0.2100042025654103 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_21_x" type="slide" axis="1 0 0" />
      <joint name="square_0_21_rz" />
      <site name="square_0_21_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_21_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_21_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_21_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_22" pos="0.2200044026875727 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_22_x" type="slide" axis="1 0 0" />
      <joint name="square_0_22_rz" />
      <site name="square_0_22_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_22_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_22_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_22_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_23" pos="0.2300046028097351 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_23_x" type="slide" axis="1 0 0" />
      <joint name="square_0_23_rz" />
      <site name="square_0_23_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_23_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_23_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_23_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_24" pos="0.2400048029318975 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_24_x" type="slide" axis="1 0 0" />
      <joint name="square_0_24_rz" />
      <site name="square_0_24_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_24_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_24_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_24_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_25" pos="0.25000500305405987 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_25_x" type="slide" axis="1 0 0" />
      <joint name="square_0_25_rz" />
      <site name="square_0_25_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_25_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_25_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_25_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_26" pos="0.2600052031762223 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_26_x" type="slide" axis="1 0 0" />
      <joint name="square_0_26_rz" />
      <site name="square_0_26_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_26_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_26_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_26_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_27" pos="0.2700054032983847 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_27_x" type="slide" axis="1 0 0" />
      <joint name="square_0_27_rz" />
      <site name="square_0_27_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_27_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_27_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_27_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_28" pos="0.2800056034205471 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_28_x" type="slide" axis="1 0 0" />
      <joint name="square_0_28_rz" />
      <site name="square_0_28_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_28_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_28_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_28_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_29" pos="0.2900058035427095 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_29_x" type="slide" axis="1 0 0" />
      <joint name="square_0_29_rz" />
      <site name="square_0_29_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_29_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_29_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_29_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_30" pos="0.30000600366487185 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_30_x" type="slide" axis="1 0 0" />
      <joint name="square_0_30_rz" />
      <site name="square_0_30_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_30_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_30_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_30_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_31" pos="0.31000620378703425 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_31_x" type="slide" axis="1 0 0" />
      <joint name="square_0_31_rz" />
      <site name="square_0_31_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_31_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_31_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_31_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_32" pos="0.32000640390919666 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_32_x" type="slide" axis="1 0 0" />
      <joint name="square_0_32_rz" />
      <site name="square_0_32_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_32_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_32_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_32_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_33" pos="0.33000660403135906 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_33_x" type="slide" axis="1 0 0" />
      <joint name="square_0_33_rz" />
      <site name="square_0_33_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_33_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_33_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_33_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_34" pos="0.34000680415352147 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_34_x" type="slide" axis="1 0 0" />
      <joint name="square_0_34_rz" />
      <site name="square_0_34_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_34_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_34_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_34_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_35" pos="0.3500070042756838 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_35_x" type="slide" axis="1 0 0" />
      <joint name="square_0_35_rz" />
      <site name="square_0_35_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_35_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_35_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_35_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_36" pos="0.3600072043978462 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_36_x" type="slide" axis="1 0 0" />
      <joint name="square_0_36_rz" />
      <site name="square_0_36_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_36_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_36_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_36_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_37" pos="0.37000740452000863 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_37_x" type="slide" axis="1 0 0" />
      <joint name="square_0_37_rz" />
      <site name="square_0_37_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_37_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_37_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_37_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_38" pos="0.38000760464217104 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_38_x" type="slide" axis="1 0 0" />
      <joint name="square_0_38_rz" />
      <site name="square_0_38_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_38_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_38_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_38_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_39" pos="0.39000780476433344 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_39_x" type="slide" axis="1 0 0" />
      <joint name="square_0_39_rz" />
      <site name="square_0_39_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_39_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_39_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_39_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_0" pos="0.0 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_0_x" type="slide" axis="1 0 0" />
      <site name="square_1_0_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_0_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_0_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_0_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_1" pos="0.010000200122162396 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_1_x" type="slide" axis="1 0 0" />
      <joint name="square_1_1_rz" />
      <site name="square_1_1_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_1_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_1_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_1_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_2" pos="0.02000040024432479 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_2_x" type="slide" axis="1 0 0" />
      <joint name="square_1_2_rz" />
      <site name="square_1_2_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_2_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_2_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_2_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_3" pos="0.030000600366487187 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_3_x" type="slide" axis="1 0 0" />
      <joint name="square_1_3_rz" />
      <site name="square_1_3_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_3_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_3_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_3_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_4" pos="0.04000080048864958 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_4_x" type="slide" axis="1 0 0" />
      <joint name="square_1_4_rz" />
      <site name="square_1_4_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_4_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_4_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_4_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_5" pos="0.050001000610811974 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_5_x" type="slide" axis="1 0 0" />
      <joint name="square_1_5_rz" />
      <site name="square_1_5_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_5_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_5_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_5_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_6" pos="0.06000120073297437 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_6_x" type="slide" axis="1 0 0" />
      <joint name="square_1_6_rz" />
      <site name="square_1_6_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_6_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_6_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_6_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_7" pos="0.07000140085513677 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_7_x" type="slide" axis="1 0 0" />
      <joint name="square_1_7_rz" />
      <site name="square_1_7_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_7_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_7_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_7_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_8" pos="0.08000160097729916 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_8_x" type="slide" axis="1 0 0" />
      <joint name="square_1_8_rz" />
      <site name="square_1_8_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_8_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_8_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_8_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_9" pos="0.09000180109946156 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_9_x" type="slide" axis="1 0 0" />
      <joint name="square_1_9_rz" />
      <site name="square_1_9_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_9_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_9_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_9_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_10" pos="0.10000200122162395 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_10_x" type="slide" axis="1 0 0" />
      <joint name="square_1_10_rz" />
      <site name="square_1_10_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_10_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_10_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_10_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_11" pos="0.11000220134378635 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_11_x" type="slide" axis="1 0 0" />
      <joint name="square_1_11_rz" />
      <site name="square_1_11_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_11_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_11_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_11_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_12" pos="0.12000240146594875 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_12_x" type="slide" axis="1 0 0" />
      <joint name="square_1_12_rz" />
      <site name="square_1_12_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_12_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_12_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_12_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_13" pos="0.13000260158811114 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_13_x" type="slide" axis="1 0 0" />
      <joint name="square_1_13_rz" />
      <site name="square_1_13_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_13_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_13_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_13_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_14" pos="0.14000280171027354 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_14_x" type="slide" axis="1 0 0" />
      <joint name="square_1_14_rz" />
      <site name="square_1_14_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_14_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_14_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_14_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_15" pos="0.15000300183243592 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_15_x" type="slide" axis="1 0 0" />
      <joint name="square_1_15_rz" />
      <site name="square_1_15_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_15_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_15_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_15_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_16" pos="0.16000320195459833 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_16_x" type="slide" axis="1 0 0" />
      <joint name="square_1_16_rz" />
      <site name="square_1_16_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_16_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_16_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_16_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_17" pos="0.17000340207676073 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_17_x" type="slide" axis="1 0 0" />
      <joint name="square_1_17_rz" />
      <site name="square_1_17_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_17_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_17_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_17_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_18" pos="0.1800036021989231 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_18_x" type="slide" axis="1 0 0" />
      <joint name="square_1_18_rz" />
      <site name="square_1_18_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_18_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_18_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_18_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_19" pos="0.19000380232108552 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_19_x" type="slide" axis="1 0 0" />
      <joint name="square_1_19_rz" />
      <site name="square_1_19_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_19_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_19_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_19_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_20" pos="0.2000040024432479 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_20_x" type="slide" axis="1 0 0" />
      <joint name="square_1_20_rz" />
      <site name="square_1_20_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_20_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_20_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_20_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_21" pos="0.2100042025654103 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_21_x" type="slide" axis="1 0 0" />
      <joint name="square_1_21_rz" />
      <site name="square_1_21_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_21_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_21_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_21_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_22" pos="0.2200044026875727 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_22_x" type="slide" axis="1 0 0" />
      <joint name="square_1_22_rz" />
      <site name="square_1_22_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_22_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_22_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_22_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_23" pos="0.2300046028097351 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_23_x" type="slide" axis="1 0 0" />
      <joint name="square_1_23_rz" />
      <site name="square_1_23_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_23_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_23_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_23_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_24" pos="0.2400048029318975 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_24_x" type="slide" axis="1 0 0" />
      <joint name="square_1_24_rz" />
      <site name="square_1_24_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_24_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_24_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_24_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_25" pos="0.25000500305405987 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_25_x" type="slide" axis="1 0 0" />
      <joint name="square_1_25_rz" />
      <site name="square_1_25_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_25_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_25_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_25_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_26" pos="0.2600052031762223 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_26_x" type="slide" axis="1 0 0" />
      <joint name="square_1_26_rz" />
      <site name="square_1_26_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_26_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_26_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_26_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_27" pos="0.2700054032983847 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_27_x" type="slide" axis="1 0 0" />
      <joint name="square_1_27_rz" />
      <site name="square_1_27_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_27_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_27_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_27_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_28" pos="0.2800056034205471 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_28_x" type="slide" axis="1 0 0" />
      <joint name="square_1_28_rz" />
      <site name="square_1_28_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_28_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_28_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_28_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_29" pos="0.2900058035427095 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_29_x" type="slide" axis="1 0 0" />
      <joint name="square_1_29_rz" />
      <site name="square_1_29_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_29_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_29_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_29_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_30" pos="0.30000600366487185 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_30_x" type="slide" axis="1 0 0" />
      <joint name="square_1_30_rz" />
      <site name="square_1_30_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_30_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_30_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_30_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_31" pos="0.31000620378703425 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_31_x" type="slide" axis="1 0 0" />
      <joint name="square_1_31_rz" />
      <site name="square_1_31_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_31_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_31_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_31_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_32" pos="0.32000640390919666 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_32_x" type="slide" axis="1 0 0" />
      <joint name="square_1_32_rz" />
      <site name="square_1_32_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_32_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_32_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_32_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_33" pos="0.33000660403135906 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_33_x" type="slide" axis="1 0 0" />
      <joint name="square_1_33_rz" />
      <site name="square_1_33_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_33_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_33_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_33_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_34" pos="0.34000680415352147 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_34_x" type="slide" axis="1 0 0" />
      <joint name="square_1_34_rz" />
      <site name="square_1_34_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_34_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_34_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_34_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_35" pos="0.3500070042756838 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_35_x" type="slide" axis="1 0 0" />
      <joint name="square_1_35_rz" />
      <site name="square_1_35_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_35_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_35_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_35_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_36" pos="0.3600072043978462 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_36_x" type="slide" axis="1 0 0" />
      <joint name="square_1_36_rz" />
      <site name="square_1_36_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_36_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_36_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_36_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_37" pos="0.37000740452000863 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_37_x" type="slide" axis="1 0 0" />
      <joint name="square_1_37_rz" />
      <site name="square_1_37_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_37_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_37_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_37_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_38" pos="0.38000760464217104 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_38_x" type="slide" axis="1 0 0" />
      <joint name="square_1_38_rz" />
      <site name="square_1_38_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_38_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_38_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_38_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_39" pos="0.39000780476433344 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_39_x" type="slide" axis="1 0 0" />
      <joint name="square_1_39_rz" />
      <site name="square_1_39_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_39_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_39_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_39_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
  </worldbody>
  <tendon>
    <spatial name="spring_h_0_0" stiffness="19235.0" springlength="0">
      <site site="square_0_0_v0" />
      <site site="square_0_1_v2" />
    </spatial>
    <fixed name="torsion_h_0_0" stiffness="0.0427" springlength="0">
      <joint joint="square_0_1_rz" coef="1" />
    </fixed>
    <spatial name="spring_h_0_1" stiffness="19235.0" springlength="0">
      <site site="square_0_1_v0" />
      <site site="square_0_2_v2" />
    </spatial>
    <fixed name="torsion_h_0_1" stiffness="0.0427" springlength="0">
      <joint joint="square_0_2_rz" coef="1" />
      <joint joint="square_0_1_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_2" stiffness="19235.0" springlength="0">
      <site site="square_0_2_v0" />
      <site site="square_0_3_v2" />
    </spatial>
    <fixed name="torsion_h_0_2" stiffness="0.0427" springlength="0">
      <joint joint="square_0_3_rz" coef="1" />
      <joint joint="square_0_2_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_3" stiffness="19235.0" springlength="0">
      <site site="square_0_3_v0" />
      <site site="square_0_4_v2" />
    </spatial>
    <fixed name="torsion_h_0_3" stiffness="0.0427" springlength="0">
      <joint joint="square_0_4_rz" coef="1" />
      <joint joint="square_0_3_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_4" stiffness="19235.0" springlength="0">
      <site site="square_0_4_v0" />
      <site site="square_0_5_v2" />
    </spatial>
    <fixed name="torsion_h_0_4" stiffness="0.0427" springlength="0">
      <joint joint="square_0_5_rz" coef="1" />
      <joint joint="square_0_4_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_5" stiffness="19235.0" springlength="0">
      <site site="square_0_5_v0" />
      <site site="square_0_6_v2" />
    </spatial>
    <fixed name="torsion_h_0_5" stiffness="0.0427" springlength="0">
      <joint joint="square_0_6_rz" coef="1" />
      <joint joint="square_0_5_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_6" stiffness="19235.0" springlength="0">
      <site site="square_0_6_v0" />
      <site site="square_0_7_v2" />
    </spatial>
    <fixed name="torsion_h_0_6" stiffness="0.0427" springlength="0">
      <joint joint="square_0_7_rz" coef="1" />
      <joint joint="square_0_6_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_7" stiffness="19235.0" springlength="0">
      <site site="square_0_7_v0" />
      <site site="square_0_8_v2" />
    </spatial>
    <fixed name="torsion_h_0_7" stiffness="0.0427" springlength="0">
      <joint joint="square_0_8_rz" coef="1" />
      <joint joint="square_0_7_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_8" stiffness="19235.0" springlength="0">
      <site site="square_0_8_v0" />
      <site site="square_0_9_v2" />
    </spatial>
    <fixed name="torsion_h_0_8" stiffness="0.0427" springlength="0">
      <joint joint="square_0_9_rz" coef="1" />
      <joint joint="square_0_8_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_9" stiffness="19235.0" springlength="0">
      <site site="square_0_9_v0" />
      <site site="square_0_10_v2" />
    </spatial>
    <fixed name="torsion_h_0_9" stiffness="0.0427" springlength="0">
      <joint joint="square_0_10_rz" coef="1" />
      <joint joint="square_0_9_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_10" stiffness="19235.0" springlength="0">
      <site site="square_0_10_v0" />
      <site site="square_0_11_v2" />
    </spatial>
    <fixed name="torsion_h_0_10" stiffness="0.0427" springlength="0">
      <joint joint="square_0_11_rz" coef="1" />
      <joint joint="square_0_10_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_11" stiffness="19235.0" springlength="0">
      <site site="square_0_11_v0" />
      <site site="square_0_12_v2" />
    </spatial>
    <fixed name="torsion_h_0_11" stiffness="0.0427" springlength="0">
      <joint joint="square_0_12_rz" coef="1" />
      <joint joint="square_0_11_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_12" stiffness="19235.0" springlength="0">
      <site site="square_0_12_v0" />
      <site site="square_0_13_v2" />
    </spatial>
    <fixed name="torsion_h_0_12" stiffness="0.0427" springlength="0">
      <joint joint="square_0_13_rz" coef="1" />
      <joint joint="square_0_12_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_13" stiffness="19235.0" springlength="0">
      <site site="square_0_13_v0" />
      <site site="square_0_14_v2" />
    </spatial>
    <fixed name="torsion_h_0_13" stiffness="0.0427" springlength="0">
      <joint joint="square_0_14_rz" coef="1" />
      <joint joint="square_0_13_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_14" stiffness="19235.0" springlength="0">
      <site site="square_0_14_v0" />
      <site site="square_0_15_v2" />
    </spatial>
    <fixed name="torsion_h_0_14" stiffness="0.0427" springlength="0">
      <joint joint="square_0_15_rz" coef="1" />
      <joint joint="square_0_14_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_15" stiffness="19235.0" springlength="0">
      <site site="square_0_15_v0" />
      <site site="square_0_16_v2" />
    </spatial>
    <fixed name="torsion_h_0_15" stiffness="0.0427" springlength="0">
      <joint joint="square_0_16_rz" coef="1" />
      <joint joint="square_0_15_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_16" stiffness="19235.0" springlength="0">
      <site site="square_0_16_v0" />
      <site site="square_0_17_v2" />
    </spatial>
    <fixed name="torsion_h_0_16" stiffness="0.0427" springlength="0">
      <joint joint="square_0_17_rz" coef="1" />
      <joint joint="square_0_16_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_17" stiffness="19235.0" springlength="0">
      <site site="square_0_17_v0" />
      <site site="square_0_18_v2" />
    </spatial>
    <fixed name="torsion_h_0_17" stiffness="0.0427" springlength="0">
      <joint joint="square_0_18_rz" coef="1" />
      <joint joint="square_0_17_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_18" stiffness="19235.0" springlength="0">
      <site site="square_0_18_v0" />
      <site site="square_0_19_v2" />
    </spatial>
    <fixed name="torsion_h_0_18" stiffness="0.0427" springlength="0">
      <joint joint="square_0_19_rz" coef="1" />
      <joint joint="square_0_18_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_19" stiffness="19235.0" springlength="0">
      <site site="square_0_19_v0" />
      <site site="square_0_20_v2" />
    </spatial>
    <fixed name="torsion_h_0_19" stiffness="0.0427" springlength="0">
      <joint joint="square_0_20_rz" coef="1" />
      <joint joint="square_0_19_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_20" stiffness="19235.0" springlength="0">
      <site site="square_0_20_v0" />
      <site site="square_0_21_v2" />
    </spatial>
    <fixed name="torsion_h_0_20" stiffness="0.0427" springlength="0">
      <joint joint="square_0_21_rz" coef="1" />
      <joint joint="square_0_20_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_21" stiffness="19235.0" springlength="0">
      <site site="square_0_21_v0" />
      <site site="square_0_22_v2" />
    </spatial>
    <fixed name="torsion_h_0_21" stiffness="0.0427" springlength="0">
      <joint joint="square_0_22_rz" coef="1" />
      <joint joint="square_0_21_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_22" stiffness="19235.0" springlength="0">
      <site site="square_0_22_v0" />
      <site site="square_0_23_v2" />
    </spatial>
    <fixed name="torsion_h_0_22" stiffness="0.0427" springlength="0">
      <joint joint="square_0_23_rz" coef="1" />
      <joint joint="square_0_22_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_23" stiffness="19235.0" springlength="0">
      <site site="square_0_23_v0" />
      <site site="square_0_24_v2" />
    </spatial>
    <fixed name="torsion_h_0_23" stiffness="0.0427" springlength="0">
      <joint joint="square_0_24_rz" coef="1" />
      <joint joint="square_0_23_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_24" stiffness="19235.0" springlength="0">
      <site site="square_0_24_v0" />
      <site site="square_0_25_v2" />
    </spatial>
    <fixed name="torsion_h_0_24" stiffness="0.0427" springlength="0">
      <joint joint="square_0_25_rz" coef="1" />
      <joint joint="square_0_24_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_25" stiffness="19235.0" springlength="0">
      <site site="square_0_25_v0" />
      <site site="square_0_26_v2" />
    </spatial>
    <fixed name="torsion_h_0_25" stiffness="0.0427" springlength="0">
      <joint joint="square_0_26_rz" coef="1" />
      <joint joint="square_0_25_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_26" stiffness="19235.0" springlength="0">
      <site site="square_0_26_v0" />
      <site site="square_0_27_v2" />
    </spatial>
    <fixed name="torsion_h_0_26" stiffness="0.0427" springlength="0">
      <joint joint="square_0_27_rz" coef="1" />
      <joint joint="square_0_26_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_27" stiffness="19235.0" springlength="0">
      <site site="square_0_27_v0" />
      <site site="square_0_28_v2" />
    </spatial>
    <fixed name="torsion_h_0_27" stiffness="0.0427" springlength="0">
      <joint joint="square_0_28_rz" coef="1" />
      <joint joint="square_0_27_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_28" stiffness="19235.0" springlength="0">
      <site site="square_0_28_v0" />
      <site site="square_0_29_v2" />
    </spatial>
    <fixed name="torsion_h_0_28" stiffness="0.0427" springlength="0">
      <joint joint="square_0_29_rz" coef="1" />
      <joint joint="square_0_28_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_29" stiffness="19235.0" springlength="0">
      <site site="square_0_29_v0" />
      <site site="square_0_30_v2" />
    </spatial>
    <fixed name="torsion_h_0_29" stiffness="0.0427" springlength="0">
      <joint joint="square_0_30_rz" coef="1" />
      <joint joint="square_0_29_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_30" stiffness="19235.0" springlength="0">
      <site site="square_0_30_v0" />
      <site site="square_0_31_v2" />
    </spatial>
    <fixed name="torsion_h_0_30" stiffness="0.0427" springlength="0">
      <joint joint="square_0_31_rz" coef="1" />
      <joint joint="square_0_30_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_31" stiffness="19235.0" springlength="0">
      <site site="square_0_31_v0" />
      <site site="square_0_32_v2" />
    </spatial>
    <fixed name="torsion_h_0_31" stiffness="0.0427" springlength="0">
      <joint joint="square_0_32_rz" coef="1" />
      <joint joint="square_0_31_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_32" stiffness="19235.0" springlength="0">
      <site site="square_0_32_v0" />
      <site site="square_0_33_v2" />
    </spatial>
    <fixed name="torsion_h_0_32" stiffness="0.0427" springlength="0">
      <joint joint="square_0_33_rz" coef="1" />
      <joint joint="square_0_32_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_33" stiffness="19235.0" springlength="0">
      <site site="square_0_33_v0" />
      <site site="square_0_34_v2" />
    </spatial>
    <fixed name="torsion_h_0_33" stiffness="0.0427" springlength="0">
      <joint joint="square_0_34_rz" coef="1" />
      <joint joint="square_0_33_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_34" stiffness="19235.0" springlength="0">
      <site site="square_0_34_v0" />
      <site site="square_0_35_v2" />
    </spatial>
    <fixed name="torsion_h_0_34" stiffness="0.0427" springlength="0">
      <joint joint="square_0_35_rz" coef="1" />
      <joint joint="square_0_34_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_35" stiffness="19235.0" springlength="0">
      <site site="square_0_35_v0" />
      <site site="square_0_36_v2" />
    </spatial>
    <fixed name="torsion_h_0_35" stiffness="0.0427" springlength="0">
      <joint joint="square_0_36_rz" coef="1" />
      <joint joint="square_0_35_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_36" stiffness="19235.0" springlength="0">
      <site site="square_0_36_v0" />
      <site site="square_0_37_v2" />
    </spatial>
    <fixed name="torsion_h_0_36" stiffness="0.0427" springlength="0">
      <joint joint="square_0_37_rz" coef="1" />
      <joint joint="square_0_36_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_37" stiffness="19235.0" springlength="0">
      <site site="square_0_37_v0" />
      <site site="square_0_38_v2" />
    </spatial>
    <fixed name="torsion_h_0_37" stiffness="0.0427" springlength="0">
      <joint joint="square_0_38_rz" coef="1" />
      <joint joint="square_0_37_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_38" stiffness="19235.0" springlength="0">
      <site site="square_0_38_v0" />
      <site site="square_0_39_v2" />
    </spatial>
    <fixed name="torsion_h_0_38" stiffness="0.0427" springlength="0">
      <joint joint="square_0_39_rz" coef="1" />
      <joint joint="square_0_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_0" stiffness="19235.0" springlength="0">
      <site site="square_1_0_v0" />
      <site site="square_1_1_v2" />
    </spatial>
    <fixed name="torsion_h_1_0" stiffness="0.0427" springlength="0">
      <joint joint="square_1_1_rz" coef="1" />
    </fixed>
    <spatial name="spring_h_1_1" stiffness="19235.0" springlength="0">
      <site site="square_1_1_v0" />
      <site site="square_1_2_v2" />
    </spatial>
    <fixed name="torsion_h_1_1" stiffness="0.0427" springlength="0">
      <joint joint="square_1_2_rz" coef="1" />
      <joint joint="square_1_1_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_2" stiffness="19235.0" springlength="0">
      <site site="square_1_2_v0" />
      <site site="square_1_3_v2" />
    </spatial>
    <fixed name="torsion_h_1_2" stiffness="0.0427" springlength="0">
      <joint joint="square_1_3_rz" coef="1" />
      <joint joint="square_1_2_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_3" stiffness="19235.0" springlength="0">
      <site site="square_1_3_v0" />
      <site site="square_1_4_v2" />
    </spatial>
    <fixed name="torsion_h_1_3" stiffness="0.0427" springlength="0">
      <joint joint="square_1_4_rz" coef="1" />
      <joint joint="square_1_3_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_4" stiffness="19235.0" springlength="0">
      <site site="square_1_4_v0" />
      <site site="square_1_5_v2" />
    </spatial>
    <fixed name="torsion_h_1_4" stiffness="0.0427" springlength="0">
      <joint joint="square_1_5_rz" coef="1" />
      <joint joint="square_1_4_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_5" stiffness="19235.0" springlength="0">
      <site site="square_1_5_v0" />
      <site site="square_1_6_v2" />
    </spatial>
    <fixed name="torsion_h_1_5" stiffness="0.0427" springlength="0">
      <joint joint="square_1_6_rz" coef="1" />
      <joint joint="square_1_5_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_6" stiffness="19235.0" springlength="0">
      <site site="square_1_6_v0" />
      <site site="square_1_7_v2" />
    </spatial>
    <fixed name="torsion_h_1_6" stiffness="0.0427" springlength="0">
      <joint joint="square_1_7_rz" coef="1" />
      <joint joint="square_1_6_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_7" stiffness="19235.0" springlength="0">
      <site site="square_1_7_v0" />
      <site site="square_1_8_v2" />
    </spatial>
    <fixed name="torsion_h_1_7" stiffness="0.0427" springlength="0">
      <joint joint="square_1_8_rz" coef="1" />
      <joint joint="square_1_7_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_8" stiffness="19235.0" springlength="0">
      <site site="square_1_8_v0" />
      <site site="square_1_9_v2" />
    </spatial>
    <fixed name="torsion_h_1_8" stiffness="0.0427" springlength="0">
      <joint joint="square_1_9_rz" coef="1" />
      <joint joint="square_1_8_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_9" stiffness="19235.0" springlength="0">
      <site site="square_1_9_v0" />
      <site site="square_1_10_v2" />
    </spatial>
    <fixed name="torsion_h_1_9" stiffness="0.0427" springlength="0">
      <joint joint="square_1_10_rz" coef="1" />
      <joint joint="square_1_9_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_10" stiffness="19235.0" springlength="0">
      <site site="square_1_10_v0" />
      <site site="square_1_11_v2" />
    </spatial>
    <fixed name="torsion_h_1_10" stiffness="0.0427" springlength="0">
      <joint joint="square_1_11_rz" coef="1" />
      <joint joint="square_1_10_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_11" stiffness="19235.0" springlength="0">
      <site site="square_1_11_v0" />
      <site site="square_1_12_v2" />
    </spatial>
    <fixed name="torsion_h_1_11" stiffness="0.0427" springlength="0">
      <joint joint="square_1_12_rz" coef="1" />
      <joint joint="square_1_11_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_12" stiffness="19235.0" springlength="0">
      <site site="square_1_12_v0" />
      <site site="square_1_13_v2" />
    </spatial>
    <fixed name="torsion_h_1_12" stiffness="0.0427" springlength="0">
      <joint joint="square_1_13_rz" coef="1" />
      <joint joint="square_1_12_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_13" stiffness="19235.0" springlength="0">
      <site site="square_1_13_v0" />
      <site site="square_1_14_v2" />
    </spatial>
    <fixed name="torsion_h_1_13" stiffness="0.0427" springlength="0">
      <joint joint="square_1_14_rz" coef="1" />
      <joint joint="square_1_13_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_14" stiffness="19235.0" springlength="0">
      <site site="square_1_14_v0" />
      <site site="square_1_15_v2" />
    </spatial>
    <fixed name="torsion_h_1_14" stiffness="0.0427" springlength="0">
      <joint joint="square_1_15_rz" coef="1" />
      <joint joint="square_1_14_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_15" stiffness="19235.0" springlength="0">
      <site site="square_1_15_v0" />
      <site site="square_1_16_v2" />
    </spatial>
    <fixed name="torsion_h_1_15" stiffness="0.0427" springlength="0">
      <joint joint="square_1_16_rz" coef="1" />
      <joint joint="square_1_15_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_16" stiffness="19235.0" springlength="0">
      <site site="square_1_16_v0" />
      <site site="square_1_17_v2" />
    </spatial>
    <fixed name="torsion_h_1_16" stiffness="0.0427" springlength="0">
      <joint joint="square_1_17_rz" coef="1" />
      <joint joint="square_1_16_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_17" stiffness="19235.0" springlength="0">
      <site site="square_1_17_v0" />
      <site site="square_1_18_v2" />
    </spatial>
    <fixed name="torsion_h_1_17" stiffness="0.0427" springlength="0">
      <joint joint="square_1_18_rz" coef="1" />
      <joint joint="square_1_17_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_18" stiffness="19235.0" springlength="0">
      <site site="square_1_18_v0" />
      <site site="square_1_19_v2" />
    </spatial>
    <fixed name="torsion_h_1_18" stiffness="0.0427" springlength="0">
      <joint joint="square_1_19_rz" coef="1" />
      <joint joint="square_1_18_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_19" stiffness="19235.0" springlength="0">
      <site site="square_1_19_v0" />
      <site site="square_1_20_v2" />
    </spatial>
    <fixed name="torsion_h_1_19" stiffness="0.0427" springlength="0">
      <joint joint="square_1_20_rz" coef="1" />
      <joint joint="square_1_19_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_20" stiffness="19235.0" springlength="0">
      <site site="square_1_20_v0" />
      <site site="square_1_21_v2" />
    </spatial>
    <fixed name="torsion_h_1_20" stiffness="0.0427" springlength="0">
      <joint joint="square_1_21_rz" coef="1" />
      <joint joint="square_1_20_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_21" stiffness="19235.0" springlength="0">
      <site site="square_1_21_v0" />
      <site site="square_1_22_v2" />
    </spatial>
    <fixed name="torsion_h_1_21" stiffness="0.0427" springlength="0">
      <joint joint="square_1_22_rz" coef="1" />
      <joint joint="square_1_21_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_22" stiffness="19235.0" springlength="0">
      <site site="square_1_22_v0" />
      <site site="square_1_23_v2" />
    </spatial>
    <fixed name="torsion_h_1_22" stiffness="0.0427" springlength="0">
      <joint joint="square_1_23_rz" coef="1" />
      <joint joint="square_1_22_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_23" stiffness="19235.0" springlength="0">
      <site site="square_1_23_v0" />
      <site site="square_1_24_v2" />
    </spatial>
    <fixed name="torsion_h_1_23" stiffness="0.0427" springlength="0">
      <joint joint="square_1_24_rz" coef="1" />
      <joint joint="square_1_23_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_24" stiffness="19235.0" springlength="0">
      <site site="square_1_24_v0" />
      <site site="square_1_25_v2" />
    </spatial>
    <fixed name="torsion_h_1_24" stiffness="0.0427" springlength="0">
      <joint joint="square_1_25_rz" coef="1" />
      <joint joint="square_1_24_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_25" stiffness="19235.0" springlength="0">
      <site site="square_1_25_v0" />
      <site site="square_1_26_v2" />
    </spatial>
    <fixed name="torsion_h_1_25" stiffness="0.0427" springlength="0">
      <joint joint="square_1_26_rz" coef="1" />
      <joint joint="square_1_25_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_26" stiffness="19235.0" springlength="0">
      <site site="square_1_26_v0" />
      <site site="square_1_27_v2" />
    </spatial>
    <fixed name="torsion_h_1_26" stiffness="0.0427" springlength="0">
      <joint joint="square_1_27_rz" coef="1" />
      <joint joint="square_1_26_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_27" stiffness="19235.0" springlength="0">
      <site site="square_1_27_v0" />
      <site site="square_1_28_v2" />
    </spatial>
    <fixed name="torsion_h_1_27" stiffness="0.0427" springlength="0">
      <joint joint="square_1_28_rz" coef="1" />
      <joint joint="square_1_27_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_28" stiffness="19235.0" springlength="0">
      <site site="square_1_28_v0" />
      <site site="square_1_29_v2" />
    </spatial>
    <fixed name="torsion_h_1_28" stiffness="0.0427" springlength="0">
      <joint joint="square_1_29_rz" coef="1" />
      <joint joint="square_1_28_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_29" stiffness="19235.0" springlength="0">
      <site site="square_1_29_v0" />
      <site site="square_1_30_v2" />
    </spatial>
    <fixed name="torsion_h_1_29" stiffness="0.0427" springlength="0">
      <joint joint="square_1_30_rz" coef="1" />
      <joint joint="square_1_29_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_30" stiffness="19235.0" springlength="0">
      <site site="square_1_30_v0" />
      <site site="square_1_31_v2" />
    </spatial>
    <fixed name="torsion_h_1_30" stiffness="0.0427" springlength="0">
      <joint joint="square_1_31_rz" coef="1" />
      <joint joint="square_1_30_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_31" stiffness="19235.0" springlength="0">
      <site site="square_1_31_v0" />
      <site site="square_1_32_v2" />
    </spatial>
    <fixed name="torsion_h_1_31" stiffness="0.0427" springlength="0">
      <joint joint="square_1_32_rz" coef="1" />
      <joint joint="square_1_31_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_32" stiffness="19235.0" springlength="0">
      <site site="square_1_32_v0" />
      <site site="square_1_33_v2" />
    </spatial>
    <fixed name="torsion_h_1_32" stiffness="0.0427" springlength="0">
      <joint joint="square_1_33_rz" coef="1" />
      <joint joint="square_1_32_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_33" stiffness="19235.0" springlength="0">
      <site site="square_1_33_v0" />
      <site site="square_1_34_v2" />
    </spatial>
    <fixed name="torsion_h_1_33" stiffness="0.0427" springlength="0">
      <joint joint="square_1_34_rz" coef="1" />
      <joint joint="square_1_33_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_34" stiffness="19235.0" springlength="0">
      <site site="square_1_34_v0" />
      <site site="square_1_35_v2" />
    </spatial>
    <fixed name="torsion_h_1_34" stiffness="0.0427" springlength="0">
      <joint joint="square_1_35_rz" coef="1" />
      <joint joint="square_1_34_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_35" stiffness="19235.0" springlength="0">
      <site site="square_1_35_v0" />
      <site site="square_1_36_v2" />
    </spatial>
    <fixed name="torsion_h_1_35" stiffness="0.0427" springlength="0">
      <joint joint="square_1_36_rz" coef="1" />
      <joint joint="square_1_35_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_36" stiffness="19235.0" springlength="0">
      <site site="square_1_36_v0" />
      <site site="square_1_37_v2" />
    </spatial>
    <fixed name="torsion_h_1_36" stiffness="0.0427" springlength="0">
      <joint joint="square_1_37_rz" coef="1" />
      <joint joint="square_1_36_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_37" stiffness="19235.0" springlength="0">
      <site site="square_1_37_v0" />
      <site site="square_1_38_v2" />
    </spatial>
    <fixed name="torsion_h_1_37" stiffness="0.0427" springlength="0">
      <joint joint="square_1_38_rz" coef="1" />
      <joint joint="square_1_37_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_38" stiffness="19235.0" springlength="0">
      <site site="square_1_38_v0" />
      <site site="square_1_39_v2" />
    </spatial>
    <fixed name="torsion_h_1_38" stiffness="0.0427" springlength="0">
      <joint joint="square_1_39_rz" coef="1" />
      <joint joint="square_1_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_0" stiffness="38470.0" springlength="0">
      <site site="square_0_0_v1" />
      <site site="square_1_0_v3" />
    </spatial>
    <spatial name="spring_v_0_1" stiffness="38470.0" springlength="0">
      <site site="square_0_1_v1" />
      <site site="square_1_1_v3" />
    </spatial>
    <fixed name="torsion_v_0_1" stiffness="0.0854" springlength="0">
      <joint joint="square_1_1_rz" coef="1" />
      <joint joint="square_0_1_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_2" stiffness="38470.0" springlength="0">
      <site site="square_0_2_v1" />
      <site site="square_1_2_v3" />
    </spatial>
    <fixed name="torsion_v_0_2" stiffness="0.0854" springlength="0">
      <joint joint="square_1_2_rz" coef="1" />
      <joint joint="square_0_2_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_3" stiffness="38470.0" springlength="0">
      <site site="square_0_3_v1" />
      <site site="square_1_3_v3" />
    </spatial>
    <fixed name="torsion_v_0_3" stiffness="0.0854" springlength="0">
      <joint joint="square_1_3_rz" coef="1" />
      <joint joint="square_0_3_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_4" stiffness="38470.0" springlength="0">
      <site site="square_0_4_v1" />
      <site site="square_1_4_v3" />
    </spatial>
    <fixed name="torsion_v_0_4" stiffness="0.0854" springlength="0">
      <joint joint="square_1_4_rz" coef="1" />
      <joint joint="square_0_4_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_5" stiffness="38470.0" springlength="0">
      <site site="square_0_5_v1" />
      <site site="square_1_5_v3" />
    </spatial>
    <fixed name="torsion_v_0_5" stiffness="0.0854" springlength="0">
      <joint joint="square_1_5_rz" coef="1" />
      <joint joint="square_0_5_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_6" stiffness="38470.0" springlength="0">
      <site site="square_0_6_v1" />
      <site site="square_1_6_v3" />
    </spatial>
    <fixed name="torsion_v_0_6" stiffness="0.0854" springlength="0">
      <joint joint="square_1_6_rz" coef="1" />
      <joint joint="square_0_6_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_7" stiffness="38470.0" springlength="0">
      <site site="square_0_7_v1" />
      <site site="square_1_7_v3" />
    </spatial>
    <fixed name="torsion_v_0_7" stiffness="0.0854" springlength="0">
      <joint joint="square_1_7_rz" coef="1" />
      <joint joint="square_0_7_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_8" stiffness="38470.0" springlength="0">
      <site site="square_0_8_v1" />
      <site site="square_1_8_v3" />
    </spatial>
    <fixed name="torsion_v_0_8" stiffness="0.0854" springlength="0">
      <joint joint="square_1_8_rz" coef="1" />
      <joint joint="square_0_8_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_9" stiffness="38470.0" springlength="0">
      <site site="square_0_9_v1" />
      <site site="square_1_9_v3" />
    </spatial>
    <fixed name="torsion_v_0_9" stiffness="0.0854" springlength="0">
      <joint joint="square_1_9_rz" coef="1" />
      <joint joint="square_0_9_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_10" stiffness="38470.0" springlength="0">
      <site site="square_0_10_v1" />
      <site site="square_1_10_v3" />
    </spatial>
    <fixed name="torsion_v_0_10" stiffness="0.0854" springlength="0">
      <joint joint="square_1_10_rz" coef="1" />
      <joint joint="square_0_10_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_11" stiffness="38470.0" springlength="0">
      <site site="square_0_11_v1" />
      <site site="square_1_11_v3" />
    </spatial>
    <fixed name="torsion_v_0_11" stiffness="0.0854" springlength="0">
      <joint joint="square_1_11_rz" coef="1" />
      <joint joint="square_0_11_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_12" stiffness="38470.0" springlength="0">
      <site site="square_0_12_v1" />
      <site site="square_1_12_v3" />
    </spatial>
    <fixed name="torsion_v_0_12" stiffness="0.0854" springlength="0">
      <joint joint="square_1_12_rz" coef="1" />
      <joint joint="square_0_12_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_13" stiffness="38470.0" springlength="0">
      <site site="square_0_13_v1" />
      <site site="square_1_13_v3" />
    </spatial>
    <fixed name="torsion_v_0_13" stiffness="0.0854" springlength="0">
      <joint joint="square_1_13_rz" coef="1" />
      <joint joint="square_0_13_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_14" stiffness="38470.0" springlength="0">
      <site site="square_0_14_v1" />
      <site site="square_1_14_v3" />
    </spatial>
    <fixed name="torsion_v_0_14" stiffness="0.0854" springlength="0">
      <joint joint="square_1_14_rz" coef="1" />
      <joint joint="square_0_14_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_15" stiffness="38470.0" springlength="0">
      <site site="square_0_15_v1" />
      <site site="square_1_15_v3" />
    </spatial>
    <fixed name="torsion_v_0_15" stiffness="0.0854" springlength="0">
      <joint joint="square_1_15_rz" coef="1" />
      <joint joint="square_0_15_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_16" stiffness="38470.0" springlength="0">
      <site site="square_0_16_v1" />
      <site site="square_1_16_v3" />
    </spatial>
    <fixed name="torsion_v_0_16" stiffness="0.0854" springlength="0">
      <joint joint="square_1_16_rz" coef="1" />
      <joint joint="square_0_16_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_17" stiffness="38470.0" springlength="0">
      <site site="square_0_17_v1" />
      <site site="square_1_17_v3" />
    </spatial>
    <fixed name="torsion_v_0_17" stiffness="0.0854" springlength="0">
      <joint joint="square_1_17_rz" coef="1" />
      <joint joint="square_0_17_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_18" stiffness="38470.0" springlength="0">
      <site site="square_0_18_v1" />
      <site site="square_1_18_v3" />
    </spatial>
    <fixed name="torsion_v_0_18" stiffness="0.0854" springlength="0">
      <joint joint="square_1_18_rz" coef="1" />
      <joint joint="square_0_18_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_19" stiffness="38470.0" springlength="0">
      <site site="square_0_19_v1" />
      <site site="square_1_19_v3" />
    </spatial>
    <fixed name="torsion_v_0_19" stiffness="0.0854" springlength="0">
      <joint joint="square_1_19_rz" coef="1" />
      <joint joint="square_0_19_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_20" stiffness="38470.0" springlength="0">
      <site site="square_0_20_v1" />
      <site site="square_1_20_v3" />
    </spatial>
    <fixed name="torsion_v_0_20" stiffness="0.0854" springlength="0">
      <joint joint="square_1_20_rz" coef="1" />
      <joint joint="square_0_20_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_21" stiffness="38470.0" springlength="0">
      <site site="square_0_21_v1" />
      <site site="square_1_21_v3" />
    </spatial>
    <fixed name="torsion_v_0_21" stiffness="0.0854" springlength="0">
      <joint joint="square_1_21_rz" coef="1" />
      <joint joint="square_0_21_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_22" stiffness="38470.0" springlength="0">
      <site site="square_0_22_v1" />
      <site site="square_1_22_v3" />
    </spatial>
    <fixed name="torsion_v_0_22" stiffness="0.0854" springlength="0">
      <joint joint="square_1_22_rz" coef="1" />
      <joint joint="square_0_22_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_23" stiffness="38470.0" springlength="0">
      <site site="square_0_23_v1" />
      <site site="square_1_23_v3" />
    </spatial>
    <fixed name="torsion_v_0_23" stiffness="0.0854" springlength="0">
      <joint joint="square_1_23_rz" coef="1" />
      <joint joint="square_0_23_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_24" stiffness="38470.0" springlength="0">
      <site site="square_0_24_v1" />
      <site site="square_1_24_v3" />
    </spatial>
    <fixed name="torsion_v_0_24" stiffness="0.0854" springlength="0">
      <joint joint="square_1_24_rz" coef="1" />
      <joint joint="square_0_24_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_25" stiffness="38470.0" springlength="0">
      <site site="square_0_25_v1" />
      <site site="square_1_25_v3" />
    </spatial>
    <fixed name="torsion_v_0_25" stiffness="0.0854" springlength="0">
      <joint joint="square_1_25_rz" coef="1" />
      <joint joint="square_0_25_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_26" stiffness="38470.0" springlength="0">
      <site site="square_0_26_v1" />
      <site site="square_1_26_v3" />
    </spatial>
    <fixed name="torsion_v_0_26" stiffness="0.0854" springlength="0">
      <joint joint="square_1_26_rz" coef="1" />
      <joint joint="square_0_26_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_27" stiffness="38470.0" springlength="0">
      <site site="square_0_27_v1" />
      <site site="square_1_27_v3" />
    </spatial>
    <fixed name="torsion_v_0_27" stiffness="0.0854" springlength="0">
      <joint joint="square_1_27_rz" coef="1" />
      <joint joint="square_0_27_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_28" stiffness="38470.0" springlength="0">
      <site site="square_0_28_v1" />
      <site site="square_1_28_v3" />
    </spatial>
    <fixed name="torsion_v_0_28" stiffness="0.0854" springlength="0">
      <joint joint="square_1_28_rz" coef="1" />
      <joint joint="square_0_28_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_29" stiffness="38470.0" springlength="0">
      <site site="square_0_29_v1" />
      <site site="square_1_29_v3" />
    </spatial>
    <fixed name="torsion_v_0_29" stiffness="0.0854" springlength="0">
      <joint joint="square_1_29_rz" coef="1" />
      <joint joint="square_0_29_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_30" stiffness="38470.0" springlength="0">
      <site site="square_0_30_v1" />
      <site site="square_1_30_v3" />
    </spatial>
    <fixed name="torsion_v_0_30" stiffness="0.0854" springlength="0">
      <joint joint="square_1_30_rz" coef="1" />
      <joint joint="square_0_30_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_31" stiffness="38470.0" springlength="0">
      <site site="square_0_31_v1" />
      <site site="square_1_31_v3" />
    </spatial>
    <fixed name="torsion_v_0_31" stiffness="0.0854" springlength="0">
      <joint joint="square_1_31_rz" coef="1" />
      <joint joint="square_0_31_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_32" stiffness="38470.0" springlength="0">
      <site site="square_0_32_v1" />
      <site site="square_1_32_v3" />
    </spatial>
    <fixed name="torsion_v_0_32" stiffness="0.0854" springlength="0">
      <joint joint="square_1_32_rz" coef="1" />
      <joint joint="square_0_32_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_33" stiffness="38470.0" springlength="0">
      <site site="square_0_33_v1" />
      <site site="square_1_33_v3" />
    </spatial>
    <fixed name="torsion_v_0_33" stiffness="0.0854" springlength="0">
      <joint joint="square_1_33_rz" coef="1" />
      <joint joint="square_0_33_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_34" stiffness="38470.0" springlength="0">
      <site site="square_0_34_v1" />
      <site site="square_1_34_v3" />
    </spatial>
    <fixed name="torsion_v_0_34" stiffness="0.0854" springlength="0">
      <joint joint="square_1_34_rz" coef="1" />
      <joint joint="square_0_34_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_35" stiffness="38470.0" springlength="0">
      <site site="square_0_35_v1" />
      <site site="square_1_35_v3" />
    </spatial>
    <fixed name="torsion_v_0_35" stiffness="0.0854" springlength="0">
      <joint joint="square_1_35_rz" coef="1" />
      <joint joint="square_0_35_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_36" stiffness="38470.0" springlength="0">
      <site site="square_0_36_v1" />
      <site site="square_1_36_v3" />
    </spatial>
    <fixed name="torsion_v_0_36" stiffness="0.0854" springlength="0">
      <joint joint="square_1_36_rz" coef="1" />
      <joint joint="square_0_36_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_37" stiffness="38470.0" springlength="0">
      <site site="square_0_37_v1" />
      <site site="square_1_37_v3" />
    </spatial>
    <fixed name="torsion_v_0_37" stiffness="0.0854" springlength="0">
      <joint joint="square_1_37_rz" coef="1" />
      <joint joint="square_0_37_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_38" stiffness="38470.0" springlength="0">
      <site site="square_0_38_v1" />
      <site site="square_1_38_v3" />
    </spatial>
    <fixed name="torsion_v_0_38" stiffness="0.0854" springlength="0">
      <joint joint="square_1_38_rz" coef="1" />
      <joint joint="square_0_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_39" stiffness="38470.0" springlength="0">
      <site site="square_0_39_v1" />
      <site site="square_1_39_v3" />
    </spatial>
    <fixed name="torsion_v_0_39" stiffness="0.0854" springlength="0">
      <joint joint="square_1_39_rz" coef="1" />
      <joint joint="square_0_39_rz" coef="-1" />
    </fixed>
  </tendon>
</mujoco>
