<mujoco model="soliton_chain">
  <compiler angle="radian" />
  <option timestep="3.3333333333333335e-05" gravity="0 0 0" integrator="RK4">
    <flag contact="disable" damper="disable" autoreset="disable" />
  </option>
  <worldbody>
    <body name="square_0_0" pos="0.0 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_0_x" type="slide" axis="1 0 0" />
      <joint name="square_0_0_rz" />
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
    <body name="square_0_40" pos="0.4000080048864958 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_40_x" type="slide" axis="1 0 0" />
      <joint name="square_0_40_rz" />
      <site name="square_0_40_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_40_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_40_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_40_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_41" pos="0.4100082050086582 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_41_x" type="slide" axis="1 0 0" />
      <joint name="square_0_41_rz" />
      <site name="square_0_41_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_41_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_41_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_41_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_42" pos="0.4200084051308206 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_42_x" type="slide" axis="1 0 0" />
      <joint name="square_0_42_rz" />
      <site name="square_0_42_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_42_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_42_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_42_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_43" pos="0.430008605252983 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_43_x" type="slide" axis="1 0 0" />
      <joint name="square_0_43_rz" />
      <site name="square_0_43_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_43_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_43_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_43_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_44" pos="0.4400088053751454 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_44_x" type="slide" axis="1 0 0" />
      <joint name="square_0_44_rz" />
      <site name="square_0_44_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_44_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_44_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_44_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_45" pos="0.4500090054973078 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_45_x" type="slide" axis="1 0 0" />
      <joint name="square_0_45_rz" />
      <site name="square_0_45_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_45_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_45_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_45_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_46" pos="0.4600092056194702 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_46_x" type="slide" axis="1 0 0" />
      <joint name="square_0_46_rz" />
      <site name="square_0_46_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_46_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_46_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_46_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_47" pos="0.4700094057416326 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_47_x" type="slide" axis="1 0 0" />
      <joint name="square_0_47_rz" />
      <site name="square_0_47_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_47_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_47_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_47_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_48" pos="0.480009605863795 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_48_x" type="slide" axis="1 0 0" />
      <joint name="square_0_48_rz" />
      <site name="square_0_48_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_48_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_48_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_48_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_49" pos="0.4900098059859574 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_49_x" type="slide" axis="1 0 0" />
      <joint name="square_0_49_rz" />
      <site name="square_0_49_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_49_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_49_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_49_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_50" pos="0.5000100061081197 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_50_x" type="slide" axis="1 0 0" />
      <joint name="square_0_50_rz" />
      <site name="square_0_50_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_50_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_50_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_50_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_51" pos="0.5100102062302821 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_51_x" type="slide" axis="1 0 0" />
      <joint name="square_0_51_rz" />
      <site name="square_0_51_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_51_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_51_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_51_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_52" pos="0.5200104063524446 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_52_x" type="slide" axis="1 0 0" />
      <joint name="square_0_52_rz" />
      <site name="square_0_52_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_52_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_52_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_52_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_53" pos="0.530010606474607 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_53_x" type="slide" axis="1 0 0" />
      <joint name="square_0_53_rz" />
      <site name="square_0_53_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_53_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_53_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_53_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_54" pos="0.5400108065967694 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_54_x" type="slide" axis="1 0 0" />
      <joint name="square_0_54_rz" />
      <site name="square_0_54_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_54_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_54_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_54_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_55" pos="0.5500110067189318 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_55_x" type="slide" axis="1 0 0" />
      <joint name="square_0_55_rz" />
      <site name="square_0_55_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_55_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_55_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_55_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_56" pos="0.5600112068410942 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_56_x" type="slide" axis="1 0 0" />
      <joint name="square_0_56_rz" />
      <site name="square_0_56_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_56_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_56_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_56_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_57" pos="0.5700114069632566 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_57_x" type="slide" axis="1 0 0" />
      <joint name="square_0_57_rz" />
      <site name="square_0_57_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_57_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_57_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_57_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_58" pos="0.580011607085419 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_58_x" type="slide" axis="1 0 0" />
      <joint name="square_0_58_rz" />
      <site name="square_0_58_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_58_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_58_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_58_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_59" pos="0.5900118072075813 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_59_x" type="slide" axis="1 0 0" />
      <joint name="square_0_59_rz" />
      <site name="square_0_59_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_59_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_59_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_59_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_60" pos="0.6000120073297437 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_60_x" type="slide" axis="1 0 0" />
      <joint name="square_0_60_rz" />
      <site name="square_0_60_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_60_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_60_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_60_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_61" pos="0.6100122074519061 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_61_x" type="slide" axis="1 0 0" />
      <joint name="square_0_61_rz" />
      <site name="square_0_61_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_61_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_61_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_61_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_62" pos="0.6200124075740685 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_62_x" type="slide" axis="1 0 0" />
      <joint name="square_0_62_rz" />
      <site name="square_0_62_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_62_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_62_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_62_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_63" pos="0.6300126076962309 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_63_x" type="slide" axis="1 0 0" />
      <joint name="square_0_63_rz" />
      <site name="square_0_63_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_63_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_63_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_63_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_64" pos="0.6400128078183933 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_64_x" type="slide" axis="1 0 0" />
      <joint name="square_0_64_rz" />
      <site name="square_0_64_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_64_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_64_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_64_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_65" pos="0.6500130079405557 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_65_x" type="slide" axis="1 0 0" />
      <joint name="square_0_65_rz" />
      <site name="square_0_65_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_65_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_65_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_65_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_66" pos="0.6600132080627181 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_66_x" type="slide" axis="1 0 0" />
      <joint name="square_0_66_rz" />
      <site name="square_0_66_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_66_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_66_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_66_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_67" pos="0.6700134081848805 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_67_x" type="slide" axis="1 0 0" />
      <joint name="square_0_67_rz" />
      <site name="square_0_67_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_67_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_67_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_67_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_68" pos="0.6800136083070429 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_68_x" type="slide" axis="1 0 0" />
      <joint name="square_0_68_rz" />
      <site name="square_0_68_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_68_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_68_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_68_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_69" pos="0.6900138084292053 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_69_x" type="slide" axis="1 0 0" />
      <joint name="square_0_69_rz" />
      <site name="square_0_69_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_69_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_69_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_69_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_70" pos="0.7000140085513676 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_70_x" type="slide" axis="1 0 0" />
      <joint name="square_0_70_rz" />
      <site name="square_0_70_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_70_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_70_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_70_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_71" pos="0.71001420867353 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_71_x" type="slide" axis="1 0 0" />
      <joint name="square_0_71_rz" />
      <site name="square_0_71_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_71_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_71_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_71_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_72" pos="0.7200144087956925 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_72_x" type="slide" axis="1 0 0" />
      <joint name="square_0_72_rz" />
      <site name="square_0_72_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_72_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_72_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_72_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_73" pos="0.7300146089178549 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_73_x" type="slide" axis="1 0 0" />
      <joint name="square_0_73_rz" />
      <site name="square_0_73_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_73_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_73_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_73_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_74" pos="0.7400148090400173 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_74_x" type="slide" axis="1 0 0" />
      <joint name="square_0_74_rz" />
      <site name="square_0_74_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_74_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_74_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_74_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_75" pos="0.7500150091621797 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_75_x" type="slide" axis="1 0 0" />
      <joint name="square_0_75_rz" />
      <site name="square_0_75_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_75_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_75_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_75_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_76" pos="0.7600152092843421 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_76_x" type="slide" axis="1 0 0" />
      <joint name="square_0_76_rz" />
      <site name="square_0_76_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_76_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_76_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_76_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_77" pos="0.7700154094065045 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_77_x" type="slide" axis="1 0 0" />
      <joint name="square_0_77_rz" />
      <site name="square_0_77_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_77_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_77_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_77_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_78" pos="0.7800156095286669 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_78_x" type="slide" axis="1 0 0" />
      <joint name="square_0_78_rz" />
      <site name="square_0_78_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_78_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_78_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_78_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_79" pos="0.7900158096508293 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_79_x" type="slide" axis="1 0 0" />
      <joint name="square_0_79_rz" />
      <site name="square_0_79_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_79_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_79_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_79_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_80" pos="0.8000160097729916 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_80_x" type="slide" axis="1 0 0" />
      <joint name="square_0_80_rz" />
      <site name="square_0_80_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_80_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_80_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_80_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_81" pos="0.810016209895154 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_81_x" type="slide" axis="1 0 0" />
      <joint name="square_0_81_rz" />
      <site name="square_0_81_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_81_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_81_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_81_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_82" pos="0.8200164100173164 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_82_x" type="slide" axis="1 0 0" />
      <joint name="square_0_82_rz" />
      <site name="square_0_82_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_82_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_82_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_82_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_83" pos="0.8300166101394788 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_83_x" type="slide" axis="1 0 0" />
      <joint name="square_0_83_rz" />
      <site name="square_0_83_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_83_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_83_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_83_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_84" pos="0.8400168102616412 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_84_x" type="slide" axis="1 0 0" />
      <joint name="square_0_84_rz" />
      <site name="square_0_84_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_84_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_84_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_84_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_85" pos="0.8500170103838036 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_85_x" type="slide" axis="1 0 0" />
      <joint name="square_0_85_rz" />
      <site name="square_0_85_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_85_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_85_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_85_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_86" pos="0.860017210505966 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_86_x" type="slide" axis="1 0 0" />
      <joint name="square_0_86_rz" />
      <site name="square_0_86_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_86_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_86_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_86_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_87" pos="0.8700174106281284 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_87_x" type="slide" axis="1 0 0" />
      <joint name="square_0_87_rz" />
      <site name="square_0_87_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_87_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_87_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_87_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_88" pos="0.8800176107502908 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_88_x" type="slide" axis="1 0 0" />
      <joint name="square_0_88_rz" />
      <site name="square_0_88_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_88_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_88_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_88_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_89" pos="0.8900178108724532 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_89_x" type="slide" axis="1 0 0" />
      <joint name="square_0_89_rz" />
      <site name="square_0_89_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_89_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_89_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_89_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_90" pos="0.9000180109946156 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_90_x" type="slide" axis="1 0 0" />
      <joint name="square_0_90_rz" />
      <site name="square_0_90_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_90_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_90_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_90_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_91" pos="0.9100182111167779 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_91_x" type="slide" axis="1 0 0" />
      <joint name="square_0_91_rz" />
      <site name="square_0_91_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_91_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_91_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_91_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_92" pos="0.9200184112389403 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_92_x" type="slide" axis="1 0 0" />
      <joint name="square_0_92_rz" />
      <site name="square_0_92_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_92_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_92_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_92_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_93" pos="0.9300186113611028 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_93_x" type="slide" axis="1 0 0" />
      <joint name="square_0_93_rz" />
      <site name="square_0_93_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_93_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_93_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_93_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_94" pos="0.9400188114832652 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_94_x" type="slide" axis="1 0 0" />
      <joint name="square_0_94_rz" />
      <site name="square_0_94_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_94_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_94_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_94_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_95" pos="0.9500190116054276 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_95_x" type="slide" axis="1 0 0" />
      <joint name="square_0_95_rz" />
      <site name="square_0_95_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_95_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_95_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_95_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_96" pos="0.96001921172759 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_96_x" type="slide" axis="1 0 0" />
      <joint name="square_0_96_rz" />
      <site name="square_0_96_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_96_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_96_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_96_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_97" pos="0.9700194118497524 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_97_x" type="slide" axis="1 0 0" />
      <joint name="square_0_97_rz" />
      <site name="square_0_97_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_97_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_97_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_97_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_98" pos="0.9800196119719148 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_98_x" type="slide" axis="1 0 0" />
      <joint name="square_0_98_rz" />
      <site name="square_0_98_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_98_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_98_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_98_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_99" pos="0.9900198120940772 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_99_x" type="slide" axis="1 0 0" />
      <joint name="square_0_99_rz" />
      <site name="square_0_99_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_99_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_99_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_99_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_100" pos="1.0000200122162395 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_100_x" type="slide" axis="1 0 0" />
      <joint name="square_0_100_rz" />
      <site name="square_0_100_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_100_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_100_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_100_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_101" pos="1.010020212338402 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_101_x" type="slide" axis="1 0 0" />
      <joint name="square_0_101_rz" />
      <site name="square_0_101_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_101_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_101_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_101_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_102" pos="1.0200204124605643 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_102_x" type="slide" axis="1 0 0" />
      <joint name="square_0_102_rz" />
      <site name="square_0_102_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_102_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_102_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_102_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_103" pos="1.0300206125827267 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_103_x" type="slide" axis="1 0 0" />
      <joint name="square_0_103_rz" />
      <site name="square_0_103_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_103_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_103_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_103_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_104" pos="1.040020812704889 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_104_x" type="slide" axis="1 0 0" />
      <joint name="square_0_104_rz" />
      <site name="square_0_104_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_104_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_104_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_104_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_105" pos="1.0500210128270515 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_105_x" type="slide" axis="1 0 0" />
      <joint name="square_0_105_rz" />
      <site name="square_0_105_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_105_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_105_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_105_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_106" pos="1.060021212949214 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_106_x" type="slide" axis="1 0 0" />
      <joint name="square_0_106_rz" />
      <site name="square_0_106_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_106_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_106_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_106_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_107" pos="1.0700214130713763 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_107_x" type="slide" axis="1 0 0" />
      <joint name="square_0_107_rz" />
      <site name="square_0_107_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_107_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_107_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_107_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_108" pos="1.0800216131935387 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_108_x" type="slide" axis="1 0 0" />
      <joint name="square_0_108_rz" />
      <site name="square_0_108_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_108_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_108_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_108_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_109" pos="1.0900218133157011 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_109_x" type="slide" axis="1 0 0" />
      <joint name="square_0_109_rz" />
      <site name="square_0_109_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_109_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_109_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_109_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_110" pos="1.1000220134378635 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_110_x" type="slide" axis="1 0 0" />
      <joint name="square_0_110_rz" />
      <site name="square_0_110_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_110_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_110_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_110_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_111" pos="1.110022213560026 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_111_x" type="slide" axis="1 0 0" />
      <joint name="square_0_111_rz" />
      <site name="square_0_111_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_111_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_111_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_111_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_112" pos="1.1200224136821884 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_112_x" type="slide" axis="1 0 0" />
      <joint name="square_0_112_rz" />
      <site name="square_0_112_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_112_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_112_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_112_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_113" pos="1.1300226138043508 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_113_x" type="slide" axis="1 0 0" />
      <joint name="square_0_113_rz" />
      <site name="square_0_113_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_113_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_113_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_113_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_114" pos="1.1400228139265132 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_114_x" type="slide" axis="1 0 0" />
      <joint name="square_0_114_rz" />
      <site name="square_0_114_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_114_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_114_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_114_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_115" pos="1.1500230140486756 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_115_x" type="slide" axis="1 0 0" />
      <joint name="square_0_115_rz" />
      <site name="square_0_115_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_115_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_115_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_115_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_116" pos="1.160023214170838 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_116_x" type="slide" axis="1 0 0" />
      <joint name="square_0_116_rz" />
      <site name="square_0_116_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_116_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_116_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_116_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_117" pos="1.1700234142930004 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_117_x" type="slide" axis="1 0 0" />
      <joint name="square_0_117_rz" />
      <site name="square_0_117_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_117_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_117_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_117_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_118" pos="1.1800236144151626 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_118_x" type="slide" axis="1 0 0" />
      <joint name="square_0_118_rz" />
      <site name="square_0_118_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_118_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_118_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_118_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_119" pos="1.190023814537325 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_119_x" type="slide" axis="1 0 0" />
      <joint name="square_0_119_rz" />
      <site name="square_0_119_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_119_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_119_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_119_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_120" pos="1.2000240146594874 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_120_x" type="slide" axis="1 0 0" />
      <joint name="square_0_120_rz" />
      <site name="square_0_120_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_120_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_120_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_120_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_121" pos="1.2100242147816498 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_121_x" type="slide" axis="1 0 0" />
      <joint name="square_0_121_rz" />
      <site name="square_0_121_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_121_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_121_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_121_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_122" pos="1.2200244149038122 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_122_x" type="slide" axis="1 0 0" />
      <joint name="square_0_122_rz" />
      <site name="square_0_122_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_122_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_122_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_122_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_123" pos="1.2300246150259746 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_123_x" type="slide" axis="1 0 0" />
      <joint name="square_0_123_rz" />
      <site name="square_0_123_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_123_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_123_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_123_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_124" pos="1.240024815148137 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_124_x" type="slide" axis="1 0 0" />
      <joint name="square_0_124_rz" />
      <site name="square_0_124_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_124_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_124_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_124_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_125" pos="1.2500250152702994 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_125_x" type="slide" axis="1 0 0" />
      <joint name="square_0_125_rz" />
      <site name="square_0_125_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_125_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_125_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_125_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_126" pos="1.2600252153924618 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_126_x" type="slide" axis="1 0 0" />
      <joint name="square_0_126_rz" />
      <site name="square_0_126_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_126_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_126_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_126_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_127" pos="1.2700254155146242 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_127_x" type="slide" axis="1 0 0" />
      <joint name="square_0_127_rz" />
      <site name="square_0_127_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_127_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_127_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_127_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_128" pos="1.2800256156367866 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_128_x" type="slide" axis="1 0 0" />
      <joint name="square_0_128_rz" />
      <site name="square_0_128_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_128_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_128_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_128_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_129" pos="1.290025815758949 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_129_x" type="slide" axis="1 0 0" />
      <joint name="square_0_129_rz" />
      <site name="square_0_129_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_129_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_129_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_129_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_130" pos="1.3000260158811114 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_130_x" type="slide" axis="1 0 0" />
      <joint name="square_0_130_rz" />
      <site name="square_0_130_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_130_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_130_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_130_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_131" pos="1.3100262160032738 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_131_x" type="slide" axis="1 0 0" />
      <joint name="square_0_131_rz" />
      <site name="square_0_131_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_131_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_131_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_131_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_132" pos="1.3200264161254363 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_132_x" type="slide" axis="1 0 0" />
      <joint name="square_0_132_rz" />
      <site name="square_0_132_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_132_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_132_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_132_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_133" pos="1.3300266162475987 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_133_x" type="slide" axis="1 0 0" />
      <joint name="square_0_133_rz" />
      <site name="square_0_133_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_133_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_133_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_133_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_134" pos="1.340026816369761 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_134_x" type="slide" axis="1 0 0" />
      <joint name="square_0_134_rz" />
      <site name="square_0_134_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_134_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_134_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_134_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_135" pos="1.3500270164919235 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_135_x" type="slide" axis="1 0 0" />
      <joint name="square_0_135_rz" />
      <site name="square_0_135_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_135_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_135_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_135_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_136" pos="1.3600272166140859 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_136_x" type="slide" axis="1 0 0" />
      <joint name="square_0_136_rz" />
      <site name="square_0_136_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_136_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_136_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_136_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_137" pos="1.3700274167362483 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_137_x" type="slide" axis="1 0 0" />
      <joint name="square_0_137_rz" />
      <site name="square_0_137_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_137_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_137_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_137_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_138" pos="1.3800276168584107 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_138_x" type="slide" axis="1 0 0" />
      <joint name="square_0_138_rz" />
      <site name="square_0_138_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_138_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_138_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_138_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_139" pos="1.3900278169805729 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_139_x" type="slide" axis="1 0 0" />
      <joint name="square_0_139_rz" />
      <site name="square_0_139_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_139_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_139_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_139_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_140" pos="1.4000280171027353 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_140_x" type="slide" axis="1 0 0" />
      <joint name="square_0_140_rz" />
      <site name="square_0_140_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_140_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_140_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_140_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_141" pos="1.4100282172248977 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_141_x" type="slide" axis="1 0 0" />
      <joint name="square_0_141_rz" />
      <site name="square_0_141_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_141_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_141_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_141_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_142" pos="1.42002841734706 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_142_x" type="slide" axis="1 0 0" />
      <joint name="square_0_142_rz" />
      <site name="square_0_142_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_142_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_142_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_142_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_143" pos="1.4300286174692225 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_143_x" type="slide" axis="1 0 0" />
      <joint name="square_0_143_rz" />
      <site name="square_0_143_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_143_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_143_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_143_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_144" pos="1.440028817591385 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_144_x" type="slide" axis="1 0 0" />
      <joint name="square_0_144_rz" />
      <site name="square_0_144_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_144_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_144_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_144_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_145" pos="1.4500290177135473 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_145_x" type="slide" axis="1 0 0" />
      <joint name="square_0_145_rz" />
      <site name="square_0_145_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_145_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_145_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_145_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_146" pos="1.4600292178357097 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_146_x" type="slide" axis="1 0 0" />
      <joint name="square_0_146_rz" />
      <site name="square_0_146_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_146_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_146_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_146_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_147" pos="1.4700294179578721 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_147_x" type="slide" axis="1 0 0" />
      <joint name="square_0_147_rz" />
      <site name="square_0_147_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_147_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_147_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_147_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_148" pos="1.4800296180800345 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_148_x" type="slide" axis="1 0 0" />
      <joint name="square_0_148_rz" />
      <site name="square_0_148_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_148_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_148_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_148_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_149" pos="1.490029818202197 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_149_x" type="slide" axis="1 0 0" />
      <joint name="square_0_149_rz" />
      <site name="square_0_149_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_149_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_149_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_149_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_150" pos="1.5000300183243593 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_150_x" type="slide" axis="1 0 0" />
      <joint name="square_0_150_rz" />
      <site name="square_0_150_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_150_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_150_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_150_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_151" pos="1.5100302184465217 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_151_x" type="slide" axis="1 0 0" />
      <joint name="square_0_151_rz" />
      <site name="square_0_151_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_151_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_151_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_151_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_152" pos="1.5200304185686841 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_152_x" type="slide" axis="1 0 0" />
      <joint name="square_0_152_rz" />
      <site name="square_0_152_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_152_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_152_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_152_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_153" pos="1.5300306186908466 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_153_x" type="slide" axis="1 0 0" />
      <joint name="square_0_153_rz" />
      <site name="square_0_153_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_153_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_153_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_153_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_154" pos="1.540030818813009 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_154_x" type="slide" axis="1 0 0" />
      <joint name="square_0_154_rz" />
      <site name="square_0_154_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_154_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_154_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_154_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_155" pos="1.5500310189351714 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_155_x" type="slide" axis="1 0 0" />
      <joint name="square_0_155_rz" />
      <site name="square_0_155_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_155_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_155_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_155_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_156" pos="1.5600312190573338 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_156_x" type="slide" axis="1 0 0" />
      <joint name="square_0_156_rz" />
      <site name="square_0_156_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_156_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_156_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_156_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_157" pos="1.5700314191794962 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_157_x" type="slide" axis="1 0 0" />
      <joint name="square_0_157_rz" />
      <site name="square_0_157_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_157_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_157_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_157_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_158" pos="1.5800316193016586 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_158_x" type="slide" axis="1 0 0" />
      <joint name="square_0_158_rz" />
      <site name="square_0_158_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_158_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_158_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_158_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_159" pos="1.590031819423821 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_159_x" type="slide" axis="1 0 0" />
      <joint name="square_0_159_rz" />
      <site name="square_0_159_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_159_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_159_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_159_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_0" pos="0.0 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_0_x" type="slide" axis="1 0 0" />
      <joint name="square_1_0_rz" />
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
    <body name="square_1_40" pos="0.4000080048864958 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_40_x" type="slide" axis="1 0 0" />
      <joint name="square_1_40_rz" />
      <site name="square_1_40_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_40_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_40_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_40_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_41" pos="0.4100082050086582 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_41_x" type="slide" axis="1 0 0" />
      <joint name="square_1_41_rz" />
      <site name="square_1_41_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_41_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_41_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_41_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_42" pos="0.4200084051308206 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_42_x" type="slide" axis="1 0 0" />
      <joint name="square_1_42_rz" />
      <site name="square_1_42_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_42_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_42_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_42_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_43" pos="0.430008605252983 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_43_x" type="slide" axis="1 0 0" />
      <joint name="square_1_43_rz" />
      <site name="square_1_43_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_43_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_43_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_43_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_44" pos="0.4400088053751454 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_44_x" type="slide" axis="1 0 0" />
      <joint name="square_1_44_rz" />
      <site name="square_1_44_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_44_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_44_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_44_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_45" pos="0.4500090054973078 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_45_x" type="slide" axis="1 0 0" />
      <joint name="square_1_45_rz" />
      <site name="square_1_45_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_45_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_45_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_45_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_46" pos="0.4600092056194702 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_46_x" type="slide" axis="1 0 0" />
      <joint name="square_1_46_rz" />
      <site name="square_1_46_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_46_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_46_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_46_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_47" pos="0.4700094057416326 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_47_x" type="slide" axis="1 0 0" />
      <joint name="square_1_47_rz" />
      <site name="square_1_47_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_47_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_47_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_47_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_48" pos="0.480009605863795 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_48_x" type="slide" axis="1 0 0" />
      <joint name="square_1_48_rz" />
      <site name="square_1_48_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_48_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_48_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_48_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_49" pos="0.4900098059859574 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_49_x" type="slide" axis="1 0 0" />
      <joint name="square_1_49_rz" />
      <site name="square_1_49_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_49_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_49_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_49_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_50" pos="0.5000100061081197 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_50_x" type="slide" axis="1 0 0" />
      <joint name="square_1_50_rz" />
      <site name="square_1_50_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_50_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_50_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_50_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_51" pos="0.5100102062302821 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_51_x" type="slide" axis="1 0 0" />
      <joint name="square_1_51_rz" />
      <site name="square_1_51_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_51_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_51_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_51_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_52" pos="0.5200104063524446 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_52_x" type="slide" axis="1 0 0" />
      <joint name="square_1_52_rz" />
      <site name="square_1_52_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_52_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_52_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_52_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_53" pos="0.530010606474607 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_53_x" type="slide" axis="1 0 0" />
      <joint name="square_1_53_rz" />
      <site name="square_1_53_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_53_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_53_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_53_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_54" pos="0.5400108065967694 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_54_x" type="slide" axis="1 0 0" />
      <joint name="square_1_54_rz" />
      <site name="square_1_54_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_54_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_54_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_54_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_55" pos="0.5500110067189318 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_55_x" type="slide" axis="1 0 0" />
      <joint name="square_1_55_rz" />
      <site name="square_1_55_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_55_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_55_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_55_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_56" pos="0.5600112068410942 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_56_x" type="slide" axis="1 0 0" />
      <joint name="square_1_56_rz" />
      <site name="square_1_56_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_56_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_56_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_56_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_57" pos="0.5700114069632566 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_57_x" type="slide" axis="1 0 0" />
      <joint name="square_1_57_rz" />
      <site name="square_1_57_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_57_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_57_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_57_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_58" pos="0.580011607085419 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_58_x" type="slide" axis="1 0 0" />
      <joint name="square_1_58_rz" />
      <site name="square_1_58_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_58_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_58_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_58_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_59" pos="0.5900118072075813 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_59_x" type="slide" axis="1 0 0" />
      <joint name="square_1_59_rz" />
      <site name="square_1_59_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_59_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_59_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_59_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_60" pos="0.6000120073297437 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_60_x" type="slide" axis="1 0 0" />
      <joint name="square_1_60_rz" />
      <site name="square_1_60_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_60_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_60_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_60_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_61" pos="0.6100122074519061 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_61_x" type="slide" axis="1 0 0" />
      <joint name="square_1_61_rz" />
      <site name="square_1_61_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_61_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_61_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_61_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_62" pos="0.6200124075740685 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_62_x" type="slide" axis="1 0 0" />
      <joint name="square_1_62_rz" />
      <site name="square_1_62_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_62_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_62_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_62_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_63" pos="0.6300126076962309 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_63_x" type="slide" axis="1 0 0" />
      <joint name="square_1_63_rz" />
      <site name="square_1_63_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_63_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_63_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_63_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_64" pos="0.6400128078183933 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_64_x" type="slide" axis="1 0 0" />
      <joint name="square_1_64_rz" />
      <site name="square_1_64_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_64_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_64_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_64_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_65" pos="0.6500130079405557 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_65_x" type="slide" axis="1 0 0" />
      <joint name="square_1_65_rz" />
      <site name="square_1_65_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_65_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_65_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_65_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_66" pos="0.6600132080627181 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_66_x" type="slide" axis="1 0 0" />
      <joint name="square_1_66_rz" />
      <site name="square_1_66_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_66_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_66_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_66_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_67" pos="0.6700134081848805 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_67_x" type="slide" axis="1 0 0" />
      <joint name="square_1_67_rz" />
      <site name="square_1_67_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_67_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_67_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_67_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_68" pos="0.6800136083070429 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_68_x" type="slide" axis="1 0 0" />
      <joint name="square_1_68_rz" />
      <site name="square_1_68_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_68_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_68_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_68_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_69" pos="0.6900138084292053 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_69_x" type="slide" axis="1 0 0" />
      <joint name="square_1_69_rz" />
      <site name="square_1_69_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_69_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_69_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_69_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_70" pos="0.7000140085513676 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_70_x" type="slide" axis="1 0 0" />
      <joint name="square_1_70_rz" />
      <site name="square_1_70_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_70_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_70_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_70_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_71" pos="0.71001420867353 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_71_x" type="slide" axis="1 0 0" />
      <joint name="square_1_71_rz" />
      <site name="square_1_71_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_71_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_71_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_71_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_72" pos="0.7200144087956925 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_72_x" type="slide" axis="1 0 0" />
      <joint name="square_1_72_rz" />
      <site name="square_1_72_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_72_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_72_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_72_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_73" pos="0.7300146089178549 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_73_x" type="slide" axis="1 0 0" />
      <joint name="square_1_73_rz" />
      <site name="square_1_73_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_73_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_73_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_73_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_74" pos="0.7400148090400173 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_74_x" type="slide" axis="1 0 0" />
      <joint name="square_1_74_rz" />
      <site name="square_1_74_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_74_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_74_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_74_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_75" pos="0.7500150091621797 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_75_x" type="slide" axis="1 0 0" />
      <joint name="square_1_75_rz" />
      <site name="square_1_75_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_75_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_75_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_75_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_76" pos="0.7600152092843421 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_76_x" type="slide" axis="1 0 0" />
      <joint name="square_1_76_rz" />
      <site name="square_1_76_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_76_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_76_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_76_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_77" pos="0.7700154094065045 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_77_x" type="slide" axis="1 0 0" />
      <joint name="square_1_77_rz" />
      <site name="square_1_77_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_77_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_77_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_77_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_78" pos="0.7800156095286669 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_78_x" type="slide" axis="1 0 0" />
      <joint name="square_1_78_rz" />
      <site name="square_1_78_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_78_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_78_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_78_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_79" pos="0.7900158096508293 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_79_x" type="slide" axis="1 0 0" />
      <joint name="square_1_79_rz" />
      <site name="square_1_79_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_79_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_79_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_79_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_80" pos="0.8000160097729916 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_80_x" type="slide" axis="1 0 0" />
      <joint name="square_1_80_rz" />
      <site name="square_1_80_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_80_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_80_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_80_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_81" pos="0.810016209895154 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_81_x" type="slide" axis="1 0 0" />
      <joint name="square_1_81_rz" />
      <site name="square_1_81_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_81_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_81_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_81_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_82" pos="0.8200164100173164 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_82_x" type="slide" axis="1 0 0" />
      <joint name="square_1_82_rz" />
      <site name="square_1_82_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_82_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_82_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_82_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_83" pos="0.8300166101394788 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_83_x" type="slide" axis="1 0 0" />
      <joint name="square_1_83_rz" />
      <site name="square_1_83_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_83_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_83_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_83_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_84" pos="0.8400168102616412 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_84_x" type="slide" axis="1 0 0" />
      <joint name="square_1_84_rz" />
      <site name="square_1_84_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_84_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_84_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_84_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_85" pos="0.8500170103838036 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_85_x" type="slide" axis="1 0 0" />
      <joint name="square_1_85_rz" />
      <site name="square_1_85_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_85_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_85_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_85_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_86" pos="0.860017210505966 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_86_x" type="slide" axis="1 0 0" />
      <joint name="square_1_86_rz" />
      <site name="square_1_86_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_86_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_86_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_86_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_87" pos="0.8700174106281284 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_87_x" type="slide" axis="1 0 0" />
      <joint name="square_1_87_rz" />
      <site name="square_1_87_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_87_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_87_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_87_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_88" pos="0.8800176107502908 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_88_x" type="slide" axis="1 0 0" />
      <joint name="square_1_88_rz" />
      <site name="square_1_88_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_88_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_88_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_88_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_89" pos="0.8900178108724532 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_89_x" type="slide" axis="1 0 0" />
      <joint name="square_1_89_rz" />
      <site name="square_1_89_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_89_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_89_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_89_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_90" pos="0.9000180109946156 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_90_x" type="slide" axis="1 0 0" />
      <joint name="square_1_90_rz" />
      <site name="square_1_90_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_90_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_90_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_90_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_91" pos="0.9100182111167779 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_91_x" type="slide" axis="1 0 0" />
      <joint name="square_1_91_rz" />
      <site name="square_1_91_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_91_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_91_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_91_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_92" pos="0.9200184112389403 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_92_x" type="slide" axis="1 0 0" />
      <joint name="square_1_92_rz" />
      <site name="square_1_92_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_92_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_92_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_92_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_93" pos="0.9300186113611028 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_93_x" type="slide" axis="1 0 0" />
      <joint name="square_1_93_rz" />
      <site name="square_1_93_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_93_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_93_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_93_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_94" pos="0.9400188114832652 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_94_x" type="slide" axis="1 0 0" />
      <joint name="square_1_94_rz" />
      <site name="square_1_94_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_94_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_94_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_94_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_95" pos="0.9500190116054276 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_95_x" type="slide" axis="1 0 0" />
      <joint name="square_1_95_rz" />
      <site name="square_1_95_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_95_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_95_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_95_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_96" pos="0.96001921172759 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_96_x" type="slide" axis="1 0 0" />
      <joint name="square_1_96_rz" />
      <site name="square_1_96_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_96_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_96_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_96_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_97" pos="0.9700194118497524 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_97_x" type="slide" axis="1 0 0" />
      <joint name="square_1_97_rz" />
      <site name="square_1_97_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_97_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_97_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_97_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_98" pos="0.9800196119719148 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_98_x" type="slide" axis="1 0 0" />
      <joint name="square_1_98_rz" />
      <site name="square_1_98_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_98_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_98_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_98_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_99" pos="0.9900198120940772 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_99_x" type="slide" axis="1 0 0" />
      <joint name="square_1_99_rz" />
      <site name="square_1_99_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_99_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_99_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_99_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_100" pos="1.0000200122162395 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_100_x" type="slide" axis="1 0 0" />
      <joint name="square_1_100_rz" />
      <site name="square_1_100_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_100_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_100_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_100_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_101" pos="1.010020212338402 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_101_x" type="slide" axis="1 0 0" />
      <joint name="square_1_101_rz" />
      <site name="square_1_101_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_101_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_101_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_101_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_102" pos="1.0200204124605643 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_102_x" type="slide" axis="1 0 0" />
      <joint name="square_1_102_rz" />
      <site name="square_1_102_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_102_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_102_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_102_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_103" pos="1.0300206125827267 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_103_x" type="slide" axis="1 0 0" />
      <joint name="square_1_103_rz" />
      <site name="square_1_103_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_103_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_103_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_103_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_104" pos="1.040020812704889 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_104_x" type="slide" axis="1 0 0" />
      <joint name="square_1_104_rz" />
      <site name="square_1_104_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_104_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_104_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_104_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_105" pos="1.0500210128270515 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_105_x" type="slide" axis="1 0 0" />
      <joint name="square_1_105_rz" />
      <site name="square_1_105_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_105_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_105_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_105_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_106" pos="1.060021212949214 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_106_x" type="slide" axis="1 0 0" />
      <joint name="square_1_106_rz" />
      <site name="square_1_106_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_106_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_106_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_106_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_107" pos="1.0700214130713763 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_107_x" type="slide" axis="1 0 0" />
      <joint name="square_1_107_rz" />
      <site name="square_1_107_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_107_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_107_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_107_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_108" pos="1.0800216131935387 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_108_x" type="slide" axis="1 0 0" />
      <joint name="square_1_108_rz" />
      <site name="square_1_108_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_108_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_108_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_108_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_109" pos="1.0900218133157011 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_109_x" type="slide" axis="1 0 0" />
      <joint name="square_1_109_rz" />
      <site name="square_1_109_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_109_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_109_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_109_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_110" pos="1.1000220134378635 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_110_x" type="slide" axis="1 0 0" />
      <joint name="square_1_110_rz" />
      <site name="square_1_110_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_110_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_110_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_110_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_111" pos="1.110022213560026 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_111_x" type="slide" axis="1 0 0" />
      <joint name="square_1_111_rz" />
      <site name="square_1_111_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_111_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_111_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_111_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_112" pos="1.1200224136821884 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_112_x" type="slide" axis="1 0 0" />
      <joint name="square_1_112_rz" />
      <site name="square_1_112_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_112_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_112_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_112_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_113" pos="1.1300226138043508 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_113_x" type="slide" axis="1 0 0" />
      <joint name="square_1_113_rz" />
      <site name="square_1_113_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_113_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_113_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_113_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_114" pos="1.1400228139265132 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_114_x" type="slide" axis="1 0 0" />
      <joint name="square_1_114_rz" />
      <site name="square_1_114_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_114_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_114_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_114_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_115" pos="1.1500230140486756 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_115_x" type="slide" axis="1 0 0" />
      <joint name="square_1_115_rz" />
      <site name="square_1_115_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_115_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_115_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_115_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_116" pos="1.160023214170838 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_116_x" type="slide" axis="1 0 0" />
      <joint name="square_1_116_rz" />
      <site name="square_1_116_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_116_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_116_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_116_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_117" pos="1.1700234142930004 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_117_x" type="slide" axis="1 0 0" />
      <joint name="square_1_117_rz" />
      <site name="square_1_117_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_117_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_117_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_117_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_118" pos="1.1800236144151626 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_118_x" type="slide" axis="1 0 0" />
      <joint name="square_1_118_rz" />
      <site name="square_1_118_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_118_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_118_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_118_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_119" pos="1.190023814537325 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_119_x" type="slide" axis="1 0 0" />
      <joint name="square_1_119_rz" />
      <site name="square_1_119_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_119_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_119_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_119_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_120" pos="1.2000240146594874 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_120_x" type="slide" axis="1 0 0" />
      <joint name="square_1_120_rz" />
      <site name="square_1_120_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_120_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_120_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_120_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_121" pos="1.2100242147816498 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_121_x" type="slide" axis="1 0 0" />
      <joint name="square_1_121_rz" />
      <site name="square_1_121_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_121_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_121_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_121_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_122" pos="1.2200244149038122 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_122_x" type="slide" axis="1 0 0" />
      <joint name="square_1_122_rz" />
      <site name="square_1_122_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_122_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_122_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_122_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_123" pos="1.2300246150259746 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_123_x" type="slide" axis="1 0 0" />
      <joint name="square_1_123_rz" />
      <site name="square_1_123_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_123_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_123_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_123_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_124" pos="1.240024815148137 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_124_x" type="slide" axis="1 0 0" />
      <joint name="square_1_124_rz" />
      <site name="square_1_124_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_124_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_124_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_124_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_125" pos="1.2500250152702994 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_125_x" type="slide" axis="1 0 0" />
      <joint name="square_1_125_rz" />
      <site name="square_1_125_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_125_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_125_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_125_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_126" pos="1.2600252153924618 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_126_x" type="slide" axis="1 0 0" />
      <joint name="square_1_126_rz" />
      <site name="square_1_126_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_126_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_126_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_126_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_127" pos="1.2700254155146242 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_127_x" type="slide" axis="1 0 0" />
      <joint name="square_1_127_rz" />
      <site name="square_1_127_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_127_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_127_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_127_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_128" pos="1.2800256156367866 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_128_x" type="slide" axis="1 0 0" />
      <joint name="square_1_128_rz" />
      <site name="square_1_128_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_128_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_128_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_128_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_129" pos="1.290025815758949 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_129_x" type="slide" axis="1 0 0" />
      <joint name="square_1_129_rz" />
      <site name="square_1_129_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_129_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_129_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_129_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_130" pos="1.3000260158811114 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_130_x" type="slide" axis="1 0 0" />
      <joint name="square_1_130_rz" />
      <site name="square_1_130_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_130_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_130_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_130_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_131" pos="1.3100262160032738 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_131_x" type="slide" axis="1 0 0" />
      <joint name="square_1_131_rz" />
      <site name="square_1_131_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_131_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_131_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_131_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_132" pos="1.3200264161254363 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_132_x" type="slide" axis="1 0 0" />
      <joint name="square_1_132_rz" />
      <site name="square_1_132_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_132_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_132_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_132_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_133" pos="1.3300266162475987 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_133_x" type="slide" axis="1 0 0" />
      <joint name="square_1_133_rz" />
      <site name="square_1_133_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_133_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_133_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_133_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_134" pos="1.340026816369761 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_134_x" type="slide" axis="1 0 0" />
      <joint name="square_1_134_rz" />
      <site name="square_1_134_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_134_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_134_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_134_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_135" pos="1.3500270164919235 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_135_x" type="slide" axis="1 0 0" />
      <joint name="square_1_135_rz" />
      <site name="square_1_135_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_135_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_135_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_135_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_136" pos="1.3600272166140859 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_136_x" type="slide" axis="1 0 0" />
      <joint name="square_1_136_rz" />
      <site name="square_1_136_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_136_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_136_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_136_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_137" pos="1.3700274167362483 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_137_x" type="slide" axis="1 0 0" />
      <joint name="square_1_137_rz" />
      <site name="square_1_137_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_137_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_137_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_137_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_138" pos="1.3800276168584107 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_138_x" type="slide" axis="1 0 0" />
      <joint name="square_1_138_rz" />
      <site name="square_1_138_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_138_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_138_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_138_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_139" pos="1.3900278169805729 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_139_x" type="slide" axis="1 0 0" />
      <joint name="square_1_139_rz" />
      <site name="square_1_139_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_139_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_139_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_139_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_140" pos="1.4000280171027353 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_140_x" type="slide" axis="1 0 0" />
      <joint name="square_1_140_rz" />
      <site name="square_1_140_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_140_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_140_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_140_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_141" pos="1.4100282172248977 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_141_x" type="slide" axis="1 0 0" />
      <joint name="square_1_141_rz" />
      <site name="square_1_141_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_141_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_141_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_141_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_142" pos="1.42002841734706 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_142_x" type="slide" axis="1 0 0" />
      <joint name="square_1_142_rz" />
      <site name="square_1_142_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_142_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_142_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_142_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_143" pos="1.4300286174692225 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_143_x" type="slide" axis="1 0 0" />
      <joint name="square_1_143_rz" />
      <site name="square_1_143_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_143_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_143_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_143_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_144" pos="1.440028817591385 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_144_x" type="slide" axis="1 0 0" />
      <joint name="square_1_144_rz" />
      <site name="square_1_144_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_144_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_144_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_144_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_145" pos="1.4500290177135473 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_145_x" type="slide" axis="1 0 0" />
      <joint name="square_1_145_rz" />
      <site name="square_1_145_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_145_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_145_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_145_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_146" pos="1.4600292178357097 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_146_x" type="slide" axis="1 0 0" />
      <joint name="square_1_146_rz" />
      <site name="square_1_146_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_146_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_146_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_146_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_147" pos="1.4700294179578721 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_147_x" type="slide" axis="1 0 0" />
      <joint name="square_1_147_rz" />
      <site name="square_1_147_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_147_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_147_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_147_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_148" pos="1.4800296180800345 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_148_x" type="slide" axis="1 0 0" />
      <joint name="square_1_148_rz" />
      <site name="square_1_148_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_148_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_148_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_148_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_149" pos="1.490029818202197 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_149_x" type="slide" axis="1 0 0" />
      <joint name="square_1_149_rz" />
      <site name="square_1_149_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_149_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_149_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_149_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_150" pos="1.5000300183243593 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_150_x" type="slide" axis="1 0 0" />
      <joint name="square_1_150_rz" />
      <site name="square_1_150_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_150_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_150_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_150_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_151" pos="1.5100302184465217 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_151_x" type="slide" axis="1 0 0" />
      <joint name="square_1_151_rz" />
      <site name="square_1_151_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_151_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_151_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_151_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_152" pos="1.5200304185686841 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_152_x" type="slide" axis="1 0 0" />
      <joint name="square_1_152_rz" />
      <site name="square_1_152_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_152_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_152_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_152_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_153" pos="1.5300306186908466 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_153_x" type="slide" axis="1 0 0" />
      <joint name="square_1_153_rz" />
      <site name="square_1_153_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_153_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_153_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_153_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_154" pos="1.540030818813009 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_154_x" type="slide" axis="1 0 0" />
      <joint name="square_1_154_rz" />
      <site name="square_1_154_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_154_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_154_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_154_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_155" pos="1.5500310189351714 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_155_x" type="slide" axis="1 0 0" />
      <joint name="square_1_155_rz" />
      <site name="square_1_155_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_155_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_155_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_155_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_156" pos="1.5600312190573338 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_156_x" type="slide" axis="1 0 0" />
      <joint name="square_1_156_rz" />
      <site name="square_1_156_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_156_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_156_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_156_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_157" pos="1.5700314191794962 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_157_x" type="slide" axis="1 0 0" />
      <joint name="square_1_157_rz" />
      <site name="square_1_157_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_157_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_157_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_157_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_158" pos="1.5800316193016586 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_158_x" type="slide" axis="1 0 0" />
      <joint name="square_1_158_rz" />
      <site name="square_1_158_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_158_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_158_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_158_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_159" pos="1.590031819423821 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_159_x" type="slide" axis="1 0 0" />
      <joint name="square_1_159_rz" />
      <site name="square_1_159_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_159_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_159_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_159_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
  </worldbody>
  <tendon>
    <spatial name="spring_h_0_0" stiffness="19235.0" springlength="0">
      <site site="square_0_0_v0" />
      <site site="square_0_1_v2" />
    </spatial>
    <fixed name="torsion_h_0_0" stiffness="0.0427" springlength="0">
      <joint joint="square_0_1_rz" coef="1" />
      <joint joint="square_0_0_rz" coef="-1" />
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
    <spatial name="spring_h_0_39" stiffness="19235.0" springlength="0">
      <site site="square_0_39_v0" />
      <site site="square_0_40_v2" />
    </spatial>
    <fixed name="torsion_h_0_39" stiffness="0.0427" springlength="0">
      <joint joint="square_0_40_rz" coef="1" />
      <joint joint="square_0_39_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_40" stiffness="19235.0" springlength="0">
      <site site="square_0_40_v0" />
      <site site="square_0_41_v2" />
    </spatial>
    <fixed name="torsion_h_0_40" stiffness="0.0427" springlength="0">
      <joint joint="square_0_41_rz" coef="1" />
      <joint joint="square_0_40_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_41" stiffness="19235.0" springlength="0">
      <site site="square_0_41_v0" />
      <site site="square_0_42_v2" />
    </spatial>
    <fixed name="torsion_h_0_41" stiffness="0.0427" springlength="0">
      <joint joint="square_0_42_rz" coef="1" />
      <joint joint="square_0_41_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_42" stiffness="19235.0" springlength="0">
      <site site="square_0_42_v0" />
      <site site="square_0_43_v2" />
    </spatial>
    <fixed name="torsion_h_0_42" stiffness="0.0427" springlength="0">
      <joint joint="square_0_43_rz" coef="1" />
      <joint joint="square_0_42_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_43" stiffness="19235.0" springlength="0">
      <site site="square_0_43_v0" />
      <site site="square_0_44_v2" />
    </spatial>
    <fixed name="torsion_h_0_43" stiffness="0.0427" springlength="0">
      <joint joint="square_0_44_rz" coef="1" />
      <joint joint="square_0_43_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_44" stiffness="19235.0" springlength="0">
      <site site="square_0_44_v0" />
      <site site="square_0_45_v2" />
    </spatial>
    <fixed name="torsion_h_0_44" stiffness="0.0427" springlength="0">
      <joint joint="square_0_45_rz" coef="1" />
      <joint joint="square_0_44_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_45" stiffness="19235.0" springlength="0">
      <site site="square_0_45_v0" />
      <site site="square_0_46_v2" />
    </spatial>
    <fixed name="torsion_h_0_45" stiffness="0.0427" springlength="0">
      <joint joint="square_0_46_rz" coef="1" />
      <joint joint="square_0_45_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_46" stiffness="19235.0" springlength="0">
      <site site="square_0_46_v0" />
      <site site="square_0_47_v2" />
    </spatial>
    <fixed name="torsion_h_0_46" stiffness="0.0427" springlength="0">
      <joint joint="square_0_47_rz" coef="1" />
      <joint joint="square_0_46_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_47" stiffness="19235.0" springlength="0">
      <site site="square_0_47_v0" />
      <site site="square_0_48_v2" />
    </spatial>
    <fixed name="torsion_h_0_47" stiffness="0.0427" springlength="0">
      <joint joint="square_0_48_rz" coef="1" />
      <joint joint="square_0_47_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_48" stiffness="19235.0" springlength="0">
      <site site="square_0_48_v0" />
      <site site="square_0_49_v2" />
    </spatial>
    <fixed name="torsion_h_0_48" stiffness="0.0427" springlength="0">
      <joint joint="square_0_49_rz" coef="1" />
      <joint joint="square_0_48_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_49" stiffness="19235.0" springlength="0">
      <site site="square_0_49_v0" />
      <site site="square_0_50_v2" />
    </spatial>
    <fixed name="torsion_h_0_49" stiffness="0.0427" springlength="0">
      <joint joint="square_0_50_rz" coef="1" />
      <joint joint="square_0_49_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_50" stiffness="19235.0" springlength="0">
      <site site="square_0_50_v0" />
      <site site="square_0_51_v2" />
    </spatial>
    <fixed name="torsion_h_0_50" stiffness="0.0427" springlength="0">
      <joint joint="square_0_51_rz" coef="1" />
      <joint joint="square_0_50_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_51" stiffness="19235.0" springlength="0">
      <site site="square_0_51_v0" />
      <site site="square_0_52_v2" />
    </spatial>
    <fixed name="torsion_h_0_51" stiffness="0.0427" springlength="0">
      <joint joint="square_0_52_rz" coef="1" />
      <joint joint="square_0_51_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_52" stiffness="19235.0" springlength="0">
      <site site="square_0_52_v0" />
      <site site="square_0_53_v2" />
    </spatial>
    <fixed name="torsion_h_0_52" stiffness="0.0427" springlength="0">
      <joint joint="square_0_53_rz" coef="1" />
      <joint joint="square_0_52_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_53" stiffness="19235.0" springlength="0">
      <site site="square_0_53_v0" />
      <site site="square_0_54_v2" />
    </spatial>
    <fixed name="torsion_h_0_53" stiffness="0.0427" springlength="0">
      <joint joint="square_0_54_rz" coef="1" />
      <joint joint="square_0_53_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_54" stiffness="19235.0" springlength="0">
      <site site="square_0_54_v0" />
      <site site="square_0_55_v2" />
    </spatial>
    <fixed name="torsion_h_0_54" stiffness="0.0427" springlength="0">
      <joint joint="square_0_55_rz" coef="1" />
      <joint joint="square_0_54_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_55" stiffness="19235.0" springlength="0">
      <site site="square_0_55_v0" />
      <site site="square_0_56_v2" />
    </spatial>
    <fixed name="torsion_h_0_55" stiffness="0.0427" springlength="0">
      <joint joint="square_0_56_rz" coef="1" />
      <joint joint="square_0_55_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_56" stiffness="19235.0" springlength="0">
      <site site="square_0_56_v0" />
      <site site="square_0_57_v2" />
    </spatial>
    <fixed name="torsion_h_0_56" stiffness="0.0427" springlength="0">
      <joint joint="square_0_57_rz" coef="1" />
      <joint joint="square_0_56_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_57" stiffness="19235.0" springlength="0">
      <site site="square_0_57_v0" />
      <site site="square_0_58_v2" />
    </spatial>
    <fixed name="torsion_h_0_57" stiffness="0.0427" springlength="0">
      <joint joint="square_0_58_rz" coef="1" />
      <joint joint="square_0_57_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_58" stiffness="19235.0" springlength="0">
      <site site="square_0_58_v0" />
      <site site="square_0_59_v2" />
    </spatial>
    <fixed name="torsion_h_0_58" stiffness="0.0427" springlength="0">
      <joint joint="square_0_59_rz" coef="1" />
      <joint joint="square_0_58_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_59" stiffness="19235.0" springlength="0">
      <site site="square_0_59_v0" />
      <site site="square_0_60_v2" />
    </spatial>
    <fixed name="torsion_h_0_59" stiffness="0.0427" springlength="0">
      <joint joint="square_0_60_rz" coef="1" />
      <joint joint="square_0_59_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_60" stiffness="19235.0" springlength="0">
      <site site="square_0_60_v0" />
      <site site="square_0_61_v2" />
    </spatial>
    <fixed name="torsion_h_0_60" stiffness="0.0427" springlength="0">
      <joint joint="square_0_61_rz" coef="1" />
      <joint joint="square_0_60_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_61" stiffness="19235.0" springlength="0">
      <site site="square_0_61_v0" />
      <site site="square_0_62_v2" />
    </spatial>
    <fixed name="torsion_h_0_61" stiffness="0.0427" springlength="0">
      <joint joint="square_0_62_rz" coef="1" />
      <joint joint="square_0_61_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_62" stiffness="19235.0" springlength="0">
      <site site="square_0_62_v0" />
      <site site="square_0_63_v2" />
    </spatial>
    <fixed name="torsion_h_0_62" stiffness="0.0427" springlength="0">
      <joint joint="square_0_63_rz" coef="1" />
      <joint joint="square_0_62_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_63" stiffness="19235.0" springlength="0">
      <site site="square_0_63_v0" />
      <site site="square_0_64_v2" />
    </spatial>
    <fixed name="torsion_h_0_63" stiffness="0.0427" springlength="0">
      <joint joint="square_0_64_rz" coef="1" />
      <joint joint="square_0_63_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_64" stiffness="19235.0" springlength="0">
      <site site="square_0_64_v0" />
      <site site="square_0_65_v2" />
    </spatial>
    <fixed name="torsion_h_0_64" stiffness="0.0427" springlength="0">
      <joint joint="square_0_65_rz" coef="1" />
      <joint joint="square_0_64_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_65" stiffness="19235.0" springlength="0">
      <site site="square_0_65_v0" />
      <site site="square_0_66_v2" />
    </spatial>
    <fixed name="torsion_h_0_65" stiffness="0.0427" springlength="0">
      <joint joint="square_0_66_rz" coef="1" />
      <joint joint="square_0_65_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_66" stiffness="19235.0" springlength="0">
      <site site="square_0_66_v0" />
      <site site="square_0_67_v2" />
    </spatial>
    <fixed name="torsion_h_0_66" stiffness="0.0427" springlength="0">
      <joint joint="square_0_67_rz" coef="1" />
      <joint joint="square_0_66_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_67" stiffness="19235.0" springlength="0">
      <site site="square_0_67_v0" />
      <site site="square_0_68_v2" />
    </spatial>
    <fixed name="torsion_h_0_67" stiffness="0.0427" springlength="0">
      <joint joint="square_0_68_rz" coef="1" />
      <joint joint="square_0_67_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_68" stiffness="19235.0" springlength="0">
      <site site="square_0_68_v0" />
      <site site="square_0_69_v2" />
    </spatial>
    <fixed name="torsion_h_0_68" stiffness="0.0427" springlength="0">
      <joint joint="square_0_69_rz" coef="1" />
      <joint joint="square_0_68_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_69" stiffness="19235.0" springlength="0">
      <site site="square_0_69_v0" />
      <site site="square_0_70_v2" />
    </spatial>
    <fixed name="torsion_h_0_69" stiffness="0.0427" springlength="0">
      <joint joint="square_0_70_rz" coef="1" />
      <joint joint="square_0_69_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_70" stiffness="19235.0" springlength="0">
      <site site="square_0_70_v0" />
      <site site="square_0_71_v2" />
    </spatial>
    <fixed name="torsion_h_0_70" stiffness="0.0427" springlength="0">
      <joint joint="square_0_71_rz" coef="1" />
      <joint joint="square_0_70_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_71" stiffness="19235.0" springlength="0">
      <site site="square_0_71_v0" />
      <site site="square_0_72_v2" />
    </spatial>
    <fixed name="torsion_h_0_71" stiffness="0.0427" springlength="0">
      <joint joint="square_0_72_rz" coef="1" />
      <joint joint="square_0_71_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_72" stiffness="19235.0" springlength="0">
      <site site="square_0_72_v0" />
      <site site="square_0_73_v2" />
    </spatial>
    <fixed name="torsion_h_0_72" stiffness="0.0427" springlength="0">
      <joint joint="square_0_73_rz" coef="1" />
      <joint joint="square_0_72_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_73" stiffness="19235.0" springlength="0">
      <site site="square_0_73_v0" />
      <site site="square_0_74_v2" />
    </spatial>
    <fixed name="torsion_h_0_73" stiffness="0.0427" springlength="0">
      <joint joint="square_0_74_rz" coef="1" />
      <joint joint="square_0_73_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_74" stiffness="19235.0" springlength="0">
      <site site="square_0_74_v0" />
      <site site="square_0_75_v2" />
    </spatial>
    <fixed name="torsion_h_0_74" stiffness="0.0427" springlength="0">
      <joint joint="square_0_75_rz" coef="1" />
      <joint joint="square_0_74_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_75" stiffness="19235.0" springlength="0">
      <site site="square_0_75_v0" />
      <site site="square_0_76_v2" />
    </spatial>
    <fixed name="torsion_h_0_75" stiffness="0.0427" springlength="0">
      <joint joint="square_0_76_rz" coef="1" />
      <joint joint="square_0_75_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_76" stiffness="19235.0" springlength="0">
      <site site="square_0_76_v0" />
      <site site="square_0_77_v2" />
    </spatial>
    <fixed name="torsion_h_0_76" stiffness="0.0427" springlength="0">
      <joint joint="square_0_77_rz" coef="1" />
      <joint joint="square_0_76_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_77" stiffness="19235.0" springlength="0">
      <site site="square_0_77_v0" />
      <site site="square_0_78_v2" />
    </spatial>
    <fixed name="torsion_h_0_77" stiffness="0.0427" springlength="0">
      <joint joint="square_0_78_rz" coef="1" />
      <joint joint="square_0_77_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_78" stiffness="19235.0" springlength="0">
      <site site="square_0_78_v0" />
      <site site="square_0_79_v2" />
    </spatial>
    <fixed name="torsion_h_0_78" stiffness="0.0427" springlength="0">
      <joint joint="square_0_79_rz" coef="1" />
      <joint joint="square_0_78_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_79" stiffness="19235.0" springlength="0">
      <site site="square_0_79_v0" />
      <site site="square_0_80_v2" />
    </spatial>
    <fixed name="torsion_h_0_79" stiffness="0.0427" springlength="0">
      <joint joint="square_0_80_rz" coef="1" />
      <joint joint="square_0_79_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_80" stiffness="19235.0" springlength="0">
      <site site="square_0_80_v0" />
      <site site="square_0_81_v2" />
    </spatial>
    <fixed name="torsion_h_0_80" stiffness="0.0427" springlength="0">
      <joint joint="square_0_81_rz" coef="1" />
      <joint joint="square_0_80_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_81" stiffness="19235.0" springlength="0">
      <site site="square_0_81_v0" />
      <site site="square_0_82_v2" />
    </spatial>
    <fixed name="torsion_h_0_81" stiffness="0.0427" springlength="0">
      <joint joint="square_0_82_rz" coef="1" />
      <joint joint="square_0_81_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_82" stiffness="19235.0" springlength="0">
      <site site="square_0_82_v0" />
      <site site="square_0_83_v2" />
    </spatial>
    <fixed name="torsion_h_0_82" stiffness="0.0427" springlength="0">
      <joint joint="square_0_83_rz" coef="1" />
      <joint joint="square_0_82_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_83" stiffness="19235.0" springlength="0">
      <site site="square_0_83_v0" />
      <site site="square_0_84_v2" />
    </spatial>
    <fixed name="torsion_h_0_83" stiffness="0.0427" springlength="0">
      <joint joint="square_0_84_rz" coef="1" />
      <joint joint="square_0_83_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_84" stiffness="19235.0" springlength="0">
      <site site="square_0_84_v0" />
      <site site="square_0_85_v2" />
    </spatial>
    <fixed name="torsion_h_0_84" stiffness="0.0427" springlength="0">
      <joint joint="square_0_85_rz" coef="1" />
      <joint joint="square_0_84_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_85" stiffness="19235.0" springlength="0">
      <site site="square_0_85_v0" />
      <site site="square_0_86_v2" />
    </spatial>
    <fixed name="torsion_h_0_85" stiffness="0.0427" springlength="0">
      <joint joint="square_0_86_rz" coef="1" />
      <joint joint="square_0_85_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_86" stiffness="19235.0" springlength="0">
      <site site="square_0_86_v0" />
      <site site="square_0_87_v2" />
    </spatial>
    <fixed name="torsion_h_0_86" stiffness="0.0427" springlength="0">
      <joint joint="square_0_87_rz" coef="1" />
      <joint joint="square_0_86_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_87" stiffness="19235.0" springlength="0">
      <site site="square_0_87_v0" />
      <site site="square_0_88_v2" />
    </spatial>
    <fixed name="torsion_h_0_87" stiffness="0.0427" springlength="0">
      <joint joint="square_0_88_rz" coef="1" />
      <joint joint="square_0_87_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_88" stiffness="19235.0" springlength="0">
      <site site="square_0_88_v0" />
      <site site="square_0_89_v2" />
    </spatial>
    <fixed name="torsion_h_0_88" stiffness="0.0427" springlength="0">
      <joint joint="square_0_89_rz" coef="1" />
      <joint joint="square_0_88_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_89" stiffness="19235.0" springlength="0">
      <site site="square_0_89_v0" />
      <site site="square_0_90_v2" />
    </spatial>
    <fixed name="torsion_h_0_89" stiffness="0.0427" springlength="0">
      <joint joint="square_0_90_rz" coef="1" />
      <joint joint="square_0_89_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_90" stiffness="19235.0" springlength="0">
      <site site="square_0_90_v0" />
      <site site="square_0_91_v2" />
    </spatial>
    <fixed name="torsion_h_0_90" stiffness="0.0427" springlength="0">
      <joint joint="square_0_91_rz" coef="1" />
      <joint joint="square_0_90_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_91" stiffness="19235.0" springlength="0">
      <site site="square_0_91_v0" />
      <site site="square_0_92_v2" />
    </spatial>
    <fixed name="torsion_h_0_91" stiffness="0.0427" springlength="0">
      <joint joint="square_0_92_rz" coef="1" />
      <joint joint="square_0_91_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_92" stiffness="19235.0" springlength="0">
      <site site="square_0_92_v0" />
      <site site="square_0_93_v2" />
    </spatial>
    <fixed name="torsion_h_0_92" stiffness="0.0427" springlength="0">
      <joint joint="square_0_93_rz" coef="1" />
      <joint joint="square_0_92_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_93" stiffness="19235.0" springlength="0">
      <site site="square_0_93_v0" />
      <site site="square_0_94_v2" />
    </spatial>
    <fixed name="torsion_h_0_93" stiffness="0.0427" springlength="0">
      <joint joint="square_0_94_rz" coef="1" />
      <joint joint="square_0_93_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_94" stiffness="19235.0" springlength="0">
      <site site="square_0_94_v0" />
      <site site="square_0_95_v2" />
    </spatial>
    <fixed name="torsion_h_0_94" stiffness="0.0427" springlength="0">
      <joint joint="square_0_95_rz" coef="1" />
      <joint joint="square_0_94_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_95" stiffness="19235.0" springlength="0">
      <site site="square_0_95_v0" />
      <site site="square_0_96_v2" />
    </spatial>
    <fixed name="torsion_h_0_95" stiffness="0.0427" springlength="0">
      <joint joint="square_0_96_rz" coef="1" />
      <joint joint="square_0_95_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_96" stiffness="19235.0" springlength="0">
      <site site="square_0_96_v0" />
      <site site="square_0_97_v2" />
    </spatial>
    <fixed name="torsion_h_0_96" stiffness="0.0427" springlength="0">
      <joint joint="square_0_97_rz" coef="1" />
      <joint joint="square_0_96_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_97" stiffness="19235.0" springlength="0">
      <site site="square_0_97_v0" />
      <site site="square_0_98_v2" />
    </spatial>
    <fixed name="torsion_h_0_97" stiffness="0.0427" springlength="0">
      <joint joint="square_0_98_rz" coef="1" />
      <joint joint="square_0_97_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_98" stiffness="19235.0" springlength="0">
      <site site="square_0_98_v0" />
      <site site="square_0_99_v2" />
    </spatial>
    <fixed name="torsion_h_0_98" stiffness="0.0427" springlength="0">
      <joint joint="square_0_99_rz" coef="1" />
      <joint joint="square_0_98_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_99" stiffness="19235.0" springlength="0">
      <site site="square_0_99_v0" />
      <site site="square_0_100_v2" />
    </spatial>
    <fixed name="torsion_h_0_99" stiffness="0.0427" springlength="0">
      <joint joint="square_0_100_rz" coef="1" />
      <joint joint="square_0_99_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_100" stiffness="19235.0" springlength="0">
      <site site="square_0_100_v0" />
      <site site="square_0_101_v2" />
    </spatial>
    <fixed name="torsion_h_0_100" stiffness="0.0427" springlength="0">
      <joint joint="square_0_101_rz" coef="1" />
      <joint joint="square_0_100_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_101" stiffness="19235.0" springlength="0">
      <site site="square_0_101_v0" />
      <site site="square_0_102_v2" />
    </spatial>
    <fixed name="torsion_h_0_101" stiffness="0.0427" springlength="0">
      <joint joint="square_0_102_rz" coef="1" />
      <joint joint="square_0_101_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_102" stiffness="19235.0" springlength="0">
      <site site="square_0_102_v0" />
      <site site="square_0_103_v2" />
    </spatial>
    <fixed name="torsion_h_0_102" stiffness="0.0427" springlength="0">
      <joint joint="square_0_103_rz" coef="1" />
      <joint joint="square_0_102_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_103" stiffness="19235.0" springlength="0">
      <site site="square_0_103_v0" />
      <site site="square_0_104_v2" />
    </spatial>
    <fixed name="torsion_h_0_103" stiffness="0.0427" springlength="0">
      <joint joint="square_0_104_rz" coef="1" />
      <joint joint="square_0_103_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_104" stiffness="19235.0" springlength="0">
      <site site="square_0_104_v0" />
      <site site="square_0_105_v2" />
    </spatial>
    <fixed name="torsion_h_0_104" stiffness="0.0427" springlength="0">
      <joint joint="square_0_105_rz" coef="1" />
      <joint joint="square_0_104_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_105" stiffness="19235.0" springlength="0">
      <site site="square_0_105_v0" />
      <site site="square_0_106_v2" />
    </spatial>
    <fixed name="torsion_h_0_105" stiffness="0.0427" springlength="0">
      <joint joint="square_0_106_rz" coef="1" />
      <joint joint="square_0_105_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_106" stiffness="19235.0" springlength="0">
      <site site="square_0_106_v0" />
      <site site="square_0_107_v2" />
    </spatial>
    <fixed name="torsion_h_0_106" stiffness="0.0427" springlength="0">
      <joint joint="square_0_107_rz" coef="1" />
      <joint joint="square_0_106_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_107" stiffness="19235.0" springlength="0">
      <site site="square_0_107_v0" />
      <site site="square_0_108_v2" />
    </spatial>
    <fixed name="torsion_h_0_107" stiffness="0.0427" springlength="0">
      <joint joint="square_0_108_rz" coef="1" />
      <joint joint="square_0_107_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_108" stiffness="19235.0" springlength="0">
      <site site="square_0_108_v0" />
      <site site="square_0_109_v2" />
    </spatial>
    <fixed name="torsion_h_0_108" stiffness="0.0427" springlength="0">
      <joint joint="square_0_109_rz" coef="1" />
      <joint joint="square_0_108_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_109" stiffness="19235.0" springlength="0">
      <site site="square_0_109_v0" />
      <site site="square_0_110_v2" />
    </spatial>
    <fixed name="torsion_h_0_109" stiffness="0.0427" springlength="0">
      <joint joint="square_0_110_rz" coef="1" />
      <joint joint="square_0_109_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_110" stiffness="19235.0" springlength="0">
      <site site="square_0_110_v0" />
      <site site="square_0_111_v2" />
    </spatial>
    <fixed name="torsion_h_0_110" stiffness="0.0427" springlength="0">
      <joint joint="square_0_111_rz" coef="1" />
      <joint joint="square_0_110_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_111" stiffness="19235.0" springlength="0">
      <site site="square_0_111_v0" />
      <site site="square_0_112_v2" />
    </spatial>
    <fixed name="torsion_h_0_111" stiffness="0.0427" springlength="0">
      <joint joint="square_0_112_rz" coef="1" />
      <joint joint="square_0_111_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_112" stiffness="19235.0" springlength="0">
      <site site="square_0_112_v0" />
      <site site="square_0_113_v2" />
    </spatial>
    <fixed name="torsion_h_0_112" stiffness="0.0427" springlength="0">
      <joint joint="square_0_113_rz" coef="1" />
      <joint joint="square_0_112_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_113" stiffness="19235.0" springlength="0">
      <site site="square_0_113_v0" />
      <site site="square_0_114_v2" />
    </spatial>
    <fixed name="torsion_h_0_113" stiffness="0.0427" springlength="0">
      <joint joint="square_0_114_rz" coef="1" />
      <joint joint="square_0_113_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_114" stiffness="19235.0" springlength="0">
      <site site="square_0_114_v0" />
      <site site="square_0_115_v2" />
    </spatial>
    <fixed name="torsion_h_0_114" stiffness="0.0427" springlength="0">
      <joint joint="square_0_115_rz" coef="1" />
      <joint joint="square_0_114_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_115" stiffness="19235.0" springlength="0">
      <site site="square_0_115_v0" />
      <site site="square_0_116_v2" />
    </spatial>
    <fixed name="torsion_h_0_115" stiffness="0.0427" springlength="0">
      <joint joint="square_0_116_rz" coef="1" />
      <joint joint="square_0_115_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_116" stiffness="19235.0" springlength="0">
      <site site="square_0_116_v0" />
      <site site="square_0_117_v2" />
    </spatial>
    <fixed name="torsion_h_0_116" stiffness="0.0427" springlength="0">
      <joint joint="square_0_117_rz" coef="1" />
      <joint joint="square_0_116_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_117" stiffness="19235.0" springlength="0">
      <site site="square_0_117_v0" />
      <site site="square_0_118_v2" />
    </spatial>
    <fixed name="torsion_h_0_117" stiffness="0.0427" springlength="0">
      <joint joint="square_0_118_rz" coef="1" />
      <joint joint="square_0_117_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_118" stiffness="19235.0" springlength="0">
      <site site="square_0_118_v0" />
      <site site="square_0_119_v2" />
    </spatial>
    <fixed name="torsion_h_0_118" stiffness="0.0427" springlength="0">
      <joint joint="square_0_119_rz" coef="1" />
      <joint joint="square_0_118_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_119" stiffness="19235.0" springlength="0">
      <site site="square_0_119_v0" />
      <site site="square_0_120_v2" />
    </spatial>
    <fixed name="torsion_h_0_119" stiffness="0.0427" springlength="0">
      <joint joint="square_0_120_rz" coef="1" />
      <joint joint="square_0_119_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_120" stiffness="19235.0" springlength="0">
      <site site="square_0_120_v0" />
      <site site="square_0_121_v2" />
    </spatial>
    <fixed name="torsion_h_0_120" stiffness="0.0427" springlength="0">
      <joint joint="square_0_121_rz" coef="1" />
      <joint joint="square_0_120_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_121" stiffness="19235.0" springlength="0">
      <site site="square_0_121_v0" />
      <site site="square_0_122_v2" />
    </spatial>
    <fixed name="torsion_h_0_121" stiffness="0.0427" springlength="0">
      <joint joint="square_0_122_rz" coef="1" />
      <joint joint="square_0_121_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_122" stiffness="19235.0" springlength="0">
      <site site="square_0_122_v0" />
      <site site="square_0_123_v2" />
    </spatial>
    <fixed name="torsion_h_0_122" stiffness="0.0427" springlength="0">
      <joint joint="square_0_123_rz" coef="1" />
      <joint joint="square_0_122_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_123" stiffness="19235.0" springlength="0">
      <site site="square_0_123_v0" />
      <site site="square_0_124_v2" />
    </spatial>
    <fixed name="torsion_h_0_123" stiffness="0.0427" springlength="0">
      <joint joint="square_0_124_rz" coef="1" />
      <joint joint="square_0_123_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_124" stiffness="19235.0" springlength="0">
      <site site="square_0_124_v0" />
      <site site="square_0_125_v2" />
    </spatial>
    <fixed name="torsion_h_0_124" stiffness="0.0427" springlength="0">
      <joint joint="square_0_125_rz" coef="1" />
      <joint joint="square_0_124_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_125" stiffness="19235.0" springlength="0">
      <site site="square_0_125_v0" />
      <site site="square_0_126_v2" />
    </spatial>
    <fixed name="torsion_h_0_125" stiffness="0.0427" springlength="0">
      <joint joint="square_0_126_rz" coef="1" />
      <joint joint="square_0_125_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_126" stiffness="19235.0" springlength="0">
      <site site="square_0_126_v0" />
      <site site="square_0_127_v2" />
    </spatial>
    <fixed name="torsion_h_0_126" stiffness="0.0427" springlength="0">
      <joint joint="square_0_127_rz" coef="1" />
      <joint joint="square_0_126_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_127" stiffness="19235.0" springlength="0">
      <site site="square_0_127_v0" />
      <site site="square_0_128_v2" />
    </spatial>
    <fixed name="torsion_h_0_127" stiffness="0.0427" springlength="0">
      <joint joint="square_0_128_rz" coef="1" />
      <joint joint="square_0_127_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_128" stiffness="19235.0" springlength="0">
      <site site="square_0_128_v0" />
      <site site="square_0_129_v2" />
    </spatial>
    <fixed name="torsion_h_0_128" stiffness="0.0427" springlength="0">
      <joint joint="square_0_129_rz" coef="1" />
      <joint joint="square_0_128_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_129" stiffness="19235.0" springlength="0">
      <site site="square_0_129_v0" />
      <site site="square_0_130_v2" />
    </spatial>
    <fixed name="torsion_h_0_129" stiffness="0.0427" springlength="0">
      <joint joint="square_0_130_rz" coef="1" />
      <joint joint="square_0_129_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_130" stiffness="19235.0" springlength="0">
      <site site="square_0_130_v0" />
      <site site="square_0_131_v2" />
    </spatial>
    <fixed name="torsion_h_0_130" stiffness="0.0427" springlength="0">
      <joint joint="square_0_131_rz" coef="1" />
      <joint joint="square_0_130_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_131" stiffness="19235.0" springlength="0">
      <site site="square_0_131_v0" />
      <site site="square_0_132_v2" />
    </spatial>
    <fixed name="torsion_h_0_131" stiffness="0.0427" springlength="0">
      <joint joint="square_0_132_rz" coef="1" />
      <joint joint="square_0_131_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_132" stiffness="19235.0" springlength="0">
      <site site="square_0_132_v0" />
      <site site="square_0_133_v2" />
    </spatial>
    <fixed name="torsion_h_0_132" stiffness="0.0427" springlength="0">
      <joint joint="square_0_133_rz" coef="1" />
      <joint joint="square_0_132_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_133" stiffness="19235.0" springlength="0">
      <site site="square_0_133_v0" />
      <site site="square_0_134_v2" />
    </spatial>
    <fixed name="torsion_h_0_133" stiffness="0.0427" springlength="0">
      <joint joint="square_0_134_rz" coef="1" />
      <joint joint="square_0_133_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_134" stiffness="19235.0" springlength="0">
      <site site="square_0_134_v0" />
      <site site="square_0_135_v2" />
    </spatial>
    <fixed name="torsion_h_0_134" stiffness="0.0427" springlength="0">
      <joint joint="square_0_135_rz" coef="1" />
      <joint joint="square_0_134_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_135" stiffness="19235.0" springlength="0">
      <site site="square_0_135_v0" />
      <site site="square_0_136_v2" />
    </spatial>
    <fixed name="torsion_h_0_135" stiffness="0.0427" springlength="0">
      <joint joint="square_0_136_rz" coef="1" />
      <joint joint="square_0_135_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_136" stiffness="19235.0" springlength="0">
      <site site="square_0_136_v0" />
      <site site="square_0_137_v2" />
    </spatial>
    <fixed name="torsion_h_0_136" stiffness="0.0427" springlength="0">
      <joint joint="square_0_137_rz" coef="1" />
      <joint joint="square_0_136_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_137" stiffness="19235.0" springlength="0">
      <site site="square_0_137_v0" />
      <site site="square_0_138_v2" />
    </spatial>
    <fixed name="torsion_h_0_137" stiffness="0.0427" springlength="0">
      <joint joint="square_0_138_rz" coef="1" />
      <joint joint="square_0_137_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_138" stiffness="19235.0" springlength="0">
      <site site="square_0_138_v0" />
      <site site="square_0_139_v2" />
    </spatial>
    <fixed name="torsion_h_0_138" stiffness="0.0427" springlength="0">
      <joint joint="square_0_139_rz" coef="1" />
      <joint joint="square_0_138_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_139" stiffness="19235.0" springlength="0">
      <site site="square_0_139_v0" />
      <site site="square_0_140_v2" />
    </spatial>
    <fixed name="torsion_h_0_139" stiffness="0.0427" springlength="0">
      <joint joint="square_0_140_rz" coef="1" />
      <joint joint="square_0_139_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_140" stiffness="19235.0" springlength="0">
      <site site="square_0_140_v0" />
      <site site="square_0_141_v2" />
    </spatial>
    <fixed name="torsion_h_0_140" stiffness="0.0427" springlength="0">
      <joint joint="square_0_141_rz" coef="1" />
      <joint joint="square_0_140_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_141" stiffness="19235.0" springlength="0">
      <site site="square_0_141_v0" />
      <site site="square_0_142_v2" />
    </spatial>
    <fixed name="torsion_h_0_141" stiffness="0.0427" springlength="0">
      <joint joint="square_0_142_rz" coef="1" />
      <joint joint="square_0_141_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_142" stiffness="19235.0" springlength="0">
      <site site="square_0_142_v0" />
      <site site="square_0_143_v2" />
    </spatial>
    <fixed name="torsion_h_0_142" stiffness="0.0427" springlength="0">
      <joint joint="square_0_143_rz" coef="1" />
      <joint joint="square_0_142_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_143" stiffness="19235.0" springlength="0">
      <site site="square_0_143_v0" />
      <site site="square_0_144_v2" />
    </spatial>
    <fixed name="torsion_h_0_143" stiffness="0.0427" springlength="0">
      <joint joint="square_0_144_rz" coef="1" />
      <joint joint="square_0_143_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_144" stiffness="19235.0" springlength="0">
      <site site="square_0_144_v0" />
      <site site="square_0_145_v2" />
    </spatial>
    <fixed name="torsion_h_0_144" stiffness="0.0427" springlength="0">
      <joint joint="square_0_145_rz" coef="1" />
      <joint joint="square_0_144_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_145" stiffness="19235.0" springlength="0">
      <site site="square_0_145_v0" />
      <site site="square_0_146_v2" />
    </spatial>
    <fixed name="torsion_h_0_145" stiffness="0.0427" springlength="0">
      <joint joint="square_0_146_rz" coef="1" />
      <joint joint="square_0_145_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_146" stiffness="19235.0" springlength="0">
      <site site="square_0_146_v0" />
      <site site="square_0_147_v2" />
    </spatial>
    <fixed name="torsion_h_0_146" stiffness="0.0427" springlength="0">
      <joint joint="square_0_147_rz" coef="1" />
      <joint joint="square_0_146_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_147" stiffness="19235.0" springlength="0">
      <site site="square_0_147_v0" />
      <site site="square_0_148_v2" />
    </spatial>
    <fixed name="torsion_h_0_147" stiffness="0.0427" springlength="0">
      <joint joint="square_0_148_rz" coef="1" />
      <joint joint="square_0_147_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_148" stiffness="19235.0" springlength="0">
      <site site="square_0_148_v0" />
      <site site="square_0_149_v2" />
    </spatial>
    <fixed name="torsion_h_0_148" stiffness="0.0427" springlength="0">
      <joint joint="square_0_149_rz" coef="1" />
      <joint joint="square_0_148_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_149" stiffness="19235.0" springlength="0">
      <site site="square_0_149_v0" />
      <site site="square_0_150_v2" />
    </spatial>
    <fixed name="torsion_h_0_149" stiffness="0.0427" springlength="0">
      <joint joint="square_0_150_rz" coef="1" />
      <joint joint="square_0_149_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_150" stiffness="19235.0" springlength="0">
      <site site="square_0_150_v0" />
      <site site="square_0_151_v2" />
    </spatial>
    <fixed name="torsion_h_0_150" stiffness="0.0427" springlength="0">
      <joint joint="square_0_151_rz" coef="1" />
      <joint joint="square_0_150_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_151" stiffness="19235.0" springlength="0">
      <site site="square_0_151_v0" />
      <site site="square_0_152_v2" />
    </spatial>
    <fixed name="torsion_h_0_151" stiffness="0.0427" springlength="0">
      <joint joint="square_0_152_rz" coef="1" />
      <joint joint="square_0_151_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_152" stiffness="19235.0" springlength="0">
      <site site="square_0_152_v0" />
      <site site="square_0_153_v2" />
    </spatial>
    <fixed name="torsion_h_0_152" stiffness="0.0427" springlength="0">
      <joint joint="square_0_153_rz" coef="1" />
      <joint joint="square_0_152_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_153" stiffness="19235.0" springlength="0">
      <site site="square_0_153_v0" />
      <site site="square_0_154_v2" />
    </spatial>
    <fixed name="torsion_h_0_153" stiffness="0.0427" springlength="0">
      <joint joint="square_0_154_rz" coef="1" />
      <joint joint="square_0_153_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_154" stiffness="19235.0" springlength="0">
      <site site="square_0_154_v0" />
      <site site="square_0_155_v2" />
    </spatial>
    <fixed name="torsion_h_0_154" stiffness="0.0427" springlength="0">
      <joint joint="square_0_155_rz" coef="1" />
      <joint joint="square_0_154_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_155" stiffness="19235.0" springlength="0">
      <site site="square_0_155_v0" />
      <site site="square_0_156_v2" />
    </spatial>
    <fixed name="torsion_h_0_155" stiffness="0.0427" springlength="0">
      <joint joint="square_0_156_rz" coef="1" />
      <joint joint="square_0_155_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_156" stiffness="19235.0" springlength="0">
      <site site="square_0_156_v0" />
      <site site="square_0_157_v2" />
    </spatial>
    <fixed name="torsion_h_0_156" stiffness="0.0427" springlength="0">
      <joint joint="square_0_157_rz" coef="1" />
      <joint joint="square_0_156_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_157" stiffness="19235.0" springlength="0">
      <site site="square_0_157_v0" />
      <site site="square_0_158_v2" />
    </spatial>
    <fixed name="torsion_h_0_157" stiffness="0.0427" springlength="0">
      <joint joint="square_0_158_rz" coef="1" />
      <joint joint="square_0_157_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_0_158" stiffness="19235.0" springlength="0">
      <site site="square_0_158_v0" />
      <site site="square_0_159_v2" />
    </spatial>
    <fixed name="torsion_h_0_158" stiffness="0.0427" springlength="0">
      <joint joint="square_0_159_rz" coef="1" />
      <joint joint="square_0_158_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_0" stiffness="19235.0" springlength="0">
      <site site="square_1_0_v0" />
      <site site="square_1_1_v2" />
    </spatial>
    <fixed name="torsion_h_1_0" stiffness="0.0427" springlength="0">
      <joint joint="square_1_1_rz" coef="1" />
      <joint joint="square_1_0_rz" coef="-1" />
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
    <spatial name="spring_h_1_39" stiffness="19235.0" springlength="0">
      <site site="square_1_39_v0" />
      <site site="square_1_40_v2" />
    </spatial>
    <fixed name="torsion_h_1_39" stiffness="0.0427" springlength="0">
      <joint joint="square_1_40_rz" coef="1" />
      <joint joint="square_1_39_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_40" stiffness="19235.0" springlength="0">
      <site site="square_1_40_v0" />
      <site site="square_1_41_v2" />
    </spatial>
    <fixed name="torsion_h_1_40" stiffness="0.0427" springlength="0">
      <joint joint="square_1_41_rz" coef="1" />
      <joint joint="square_1_40_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_41" stiffness="19235.0" springlength="0">
      <site site="square_1_41_v0" />
      <site site="square_1_42_v2" />
    </spatial>
    <fixed name="torsion_h_1_41" stiffness="0.0427" springlength="0">
      <joint joint="square_1_42_rz" coef="1" />
      <joint joint="square_1_41_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_42" stiffness="19235.0" springlength="0">
      <site site="square_1_42_v0" />
      <site site="square_1_43_v2" />
    </spatial>
    <fixed name="torsion_h_1_42" stiffness="0.0427" springlength="0">
      <joint joint="square_1_43_rz" coef="1" />
      <joint joint="square_1_42_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_43" stiffness="19235.0" springlength="0">
      <site site="square_1_43_v0" />
      <site site="square_1_44_v2" />
    </spatial>
    <fixed name="torsion_h_1_43" stiffness="0.0427" springlength="0">
      <joint joint="square_1_44_rz" coef="1" />
      <joint joint="square_1_43_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_44" stiffness="19235.0" springlength="0">
      <site site="square_1_44_v0" />
      <site site="square_1_45_v2" />
    </spatial>
    <fixed name="torsion_h_1_44" stiffness="0.0427" springlength="0">
      <joint joint="square_1_45_rz" coef="1" />
      <joint joint="square_1_44_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_45" stiffness="19235.0" springlength="0">
      <site site="square_1_45_v0" />
      <site site="square_1_46_v2" />
    </spatial>
    <fixed name="torsion_h_1_45" stiffness="0.0427" springlength="0">
      <joint joint="square_1_46_rz" coef="1" />
      <joint joint="square_1_45_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_46" stiffness="19235.0" springlength="0">
      <site site="square_1_46_v0" />
      <site site="square_1_47_v2" />
    </spatial>
    <fixed name="torsion_h_1_46" stiffness="0.0427" springlength="0">
      <joint joint="square_1_47_rz" coef="1" />
      <joint joint="square_1_46_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_47" stiffness="19235.0" springlength="0">
      <site site="square_1_47_v0" />
      <site site="square_1_48_v2" />
    </spatial>
    <fixed name="torsion_h_1_47" stiffness="0.0427" springlength="0">
      <joint joint="square_1_48_rz" coef="1" />
      <joint joint="square_1_47_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_48" stiffness="19235.0" springlength="0">
      <site site="square_1_48_v0" />
      <site site="square_1_49_v2" />
    </spatial>
    <fixed name="torsion_h_1_48" stiffness="0.0427" springlength="0">
      <joint joint="square_1_49_rz" coef="1" />
      <joint joint="square_1_48_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_49" stiffness="19235.0" springlength="0">
      <site site="square_1_49_v0" />
      <site site="square_1_50_v2" />
    </spatial>
    <fixed name="torsion_h_1_49" stiffness="0.0427" springlength="0">
      <joint joint="square_1_50_rz" coef="1" />
      <joint joint="square_1_49_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_50" stiffness="19235.0" springlength="0">
      <site site="square_1_50_v0" />
      <site site="square_1_51_v2" />
    </spatial>
    <fixed name="torsion_h_1_50" stiffness="0.0427" springlength="0">
      <joint joint="square_1_51_rz" coef="1" />
      <joint joint="square_1_50_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_51" stiffness="19235.0" springlength="0">
      <site site="square_1_51_v0" />
      <site site="square_1_52_v2" />
    </spatial>
    <fixed name="torsion_h_1_51" stiffness="0.0427" springlength="0">
      <joint joint="square_1_52_rz" coef="1" />
      <joint joint="square_1_51_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_52" stiffness="19235.0" springlength="0">
      <site site="square_1_52_v0" />
      <site site="square_1_53_v2" />
    </spatial>
    <fixed name="torsion_h_1_52" stiffness="0.0427" springlength="0">
      <joint joint="square_1_53_rz" coef="1" />
      <joint joint="square_1_52_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_53" stiffness="19235.0" springlength="0">
      <site site="square_1_53_v0" />
      <site site="square_1_54_v2" />
    </spatial>
    <fixed name="torsion_h_1_53" stiffness="0.0427" springlength="0">
      <joint joint="square_1_54_rz" coef="1" />
      <joint joint="square_1_53_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_54" stiffness="19235.0" springlength="0">
      <site site="square_1_54_v0" />
      <site site="square_1_55_v2" />
    </spatial>
    <fixed name="torsion_h_1_54" stiffness="0.0427" springlength="0">
      <joint joint="square_1_55_rz" coef="1" />
      <joint joint="square_1_54_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_55" stiffness="19235.0" springlength="0">
      <site site="square_1_55_v0" />
      <site site="square_1_56_v2" />
    </spatial>
    <fixed name="torsion_h_1_55" stiffness="0.0427" springlength="0">
      <joint joint="square_1_56_rz" coef="1" />
      <joint joint="square_1_55_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_56" stiffness="19235.0" springlength="0">
      <site site="square_1_56_v0" />
      <site site="square_1_57_v2" />
    </spatial>
    <fixed name="torsion_h_1_56" stiffness="0.0427" springlength="0">
      <joint joint="square_1_57_rz" coef="1" />
      <joint joint="square_1_56_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_57" stiffness="19235.0" springlength="0">
      <site site="square_1_57_v0" />
      <site site="square_1_58_v2" />
    </spatial>
    <fixed name="torsion_h_1_57" stiffness="0.0427" springlength="0">
      <joint joint="square_1_58_rz" coef="1" />
      <joint joint="square_1_57_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_58" stiffness="19235.0" springlength="0">
      <site site="square_1_58_v0" />
      <site site="square_1_59_v2" />
    </spatial>
    <fixed name="torsion_h_1_58" stiffness="0.0427" springlength="0">
      <joint joint="square_1_59_rz" coef="1" />
      <joint joint="square_1_58_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_59" stiffness="19235.0" springlength="0">
      <site site="square_1_59_v0" />
      <site site="square_1_60_v2" />
    </spatial>
    <fixed name="torsion_h_1_59" stiffness="0.0427" springlength="0">
      <joint joint="square_1_60_rz" coef="1" />
      <joint joint="square_1_59_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_60" stiffness="19235.0" springlength="0">
      <site site="square_1_60_v0" />
      <site site="square_1_61_v2" />
    </spatial>
    <fixed name="torsion_h_1_60" stiffness="0.0427" springlength="0">
      <joint joint="square_1_61_rz" coef="1" />
      <joint joint="square_1_60_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_61" stiffness="19235.0" springlength="0">
      <site site="square_1_61_v0" />
      <site site="square_1_62_v2" />
    </spatial>
    <fixed name="torsion_h_1_61" stiffness="0.0427" springlength="0">
      <joint joint="square_1_62_rz" coef="1" />
      <joint joint="square_1_61_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_62" stiffness="19235.0" springlength="0">
      <site site="square_1_62_v0" />
      <site site="square_1_63_v2" />
    </spatial>
    <fixed name="torsion_h_1_62" stiffness="0.0427" springlength="0">
      <joint joint="square_1_63_rz" coef="1" />
      <joint joint="square_1_62_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_63" stiffness="19235.0" springlength="0">
      <site site="square_1_63_v0" />
      <site site="square_1_64_v2" />
    </spatial>
    <fixed name="torsion_h_1_63" stiffness="0.0427" springlength="0">
      <joint joint="square_1_64_rz" coef="1" />
      <joint joint="square_1_63_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_64" stiffness="19235.0" springlength="0">
      <site site="square_1_64_v0" />
      <site site="square_1_65_v2" />
    </spatial>
    <fixed name="torsion_h_1_64" stiffness="0.0427" springlength="0">
      <joint joint="square_1_65_rz" coef="1" />
      <joint joint="square_1_64_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_65" stiffness="19235.0" springlength="0">
      <site site="square_1_65_v0" />
      <site site="square_1_66_v2" />
    </spatial>
    <fixed name="torsion_h_1_65" stiffness="0.0427" springlength="0">
      <joint joint="square_1_66_rz" coef="1" />
      <joint joint="square_1_65_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_66" stiffness="19235.0" springlength="0">
      <site site="square_1_66_v0" />
      <site site="square_1_67_v2" />
    </spatial>
    <fixed name="torsion_h_1_66" stiffness="0.0427" springlength="0">
      <joint joint="square_1_67_rz" coef="1" />
      <joint joint="square_1_66_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_67" stiffness="19235.0" springlength="0">
      <site site="square_1_67_v0" />
      <site site="square_1_68_v2" />
    </spatial>
    <fixed name="torsion_h_1_67" stiffness="0.0427" springlength="0">
      <joint joint="square_1_68_rz" coef="1" />
      <joint joint="square_1_67_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_68" stiffness="19235.0" springlength="0">
      <site site="square_1_68_v0" />
      <site site="square_1_69_v2" />
    </spatial>
    <fixed name="torsion_h_1_68" stiffness="0.0427" springlength="0">
      <joint joint="square_1_69_rz" coef="1" />
      <joint joint="square_1_68_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_69" stiffness="19235.0" springlength="0">
      <site site="square_1_69_v0" />
      <site site="square_1_70_v2" />
    </spatial>
    <fixed name="torsion_h_1_69" stiffness="0.0427" springlength="0">
      <joint joint="square_1_70_rz" coef="1" />
      <joint joint="square_1_69_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_70" stiffness="19235.0" springlength="0">
      <site site="square_1_70_v0" />
      <site site="square_1_71_v2" />
    </spatial>
    <fixed name="torsion_h_1_70" stiffness="0.0427" springlength="0">
      <joint joint="square_1_71_rz" coef="1" />
      <joint joint="square_1_70_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_71" stiffness="19235.0" springlength="0">
      <site site="square_1_71_v0" />
      <site site="square_1_72_v2" />
    </spatial>
    <fixed name="torsion_h_1_71" stiffness="0.0427" springlength="0">
      <joint joint="square_1_72_rz" coef="1" />
      <joint joint="square_1_71_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_72" stiffness="19235.0" springlength="0">
      <site site="square_1_72_v0" />
      <site site="square_1_73_v2" />
    </spatial>
    <fixed name="torsion_h_1_72" stiffness="0.0427" springlength="0">
      <joint joint="square_1_73_rz" coef="1" />
      <joint joint="square_1_72_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_73" stiffness="19235.0" springlength="0">
      <site site="square_1_73_v0" />
      <site site="square_1_74_v2" />
    </spatial>
    <fixed name="torsion_h_1_73" stiffness="0.0427" springlength="0">
      <joint joint="square_1_74_rz" coef="1" />
      <joint joint="square_1_73_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_74" stiffness="19235.0" springlength="0">
      <site site="square_1_74_v0" />
      <site site="square_1_75_v2" />
    </spatial>
    <fixed name="torsion_h_1_74" stiffness="0.0427" springlength="0">
      <joint joint="square_1_75_rz" coef="1" />
      <joint joint="square_1_74_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_75" stiffness="19235.0" springlength="0">
      <site site="square_1_75_v0" />
      <site site="square_1_76_v2" />
    </spatial>
    <fixed name="torsion_h_1_75" stiffness="0.0427" springlength="0">
      <joint joint="square_1_76_rz" coef="1" />
      <joint joint="square_1_75_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_76" stiffness="19235.0" springlength="0">
      <site site="square_1_76_v0" />
      <site site="square_1_77_v2" />
    </spatial>
    <fixed name="torsion_h_1_76" stiffness="0.0427" springlength="0">
      <joint joint="square_1_77_rz" coef="1" />
      <joint joint="square_1_76_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_77" stiffness="19235.0" springlength="0">
      <site site="square_1_77_v0" />
      <site site="square_1_78_v2" />
    </spatial>
    <fixed name="torsion_h_1_77" stiffness="0.0427" springlength="0">
      <joint joint="square_1_78_rz" coef="1" />
      <joint joint="square_1_77_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_78" stiffness="19235.0" springlength="0">
      <site site="square_1_78_v0" />
      <site site="square_1_79_v2" />
    </spatial>
    <fixed name="torsion_h_1_78" stiffness="0.0427" springlength="0">
      <joint joint="square_1_79_rz" coef="1" />
      <joint joint="square_1_78_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_79" stiffness="19235.0" springlength="0">
      <site site="square_1_79_v0" />
      <site site="square_1_80_v2" />
    </spatial>
    <fixed name="torsion_h_1_79" stiffness="0.0427" springlength="0">
      <joint joint="square_1_80_rz" coef="1" />
      <joint joint="square_1_79_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_80" stiffness="19235.0" springlength="0">
      <site site="square_1_80_v0" />
      <site site="square_1_81_v2" />
    </spatial>
    <fixed name="torsion_h_1_80" stiffness="0.0427" springlength="0">
      <joint joint="square_1_81_rz" coef="1" />
      <joint joint="square_1_80_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_81" stiffness="19235.0" springlength="0">
      <site site="square_1_81_v0" />
      <site site="square_1_82_v2" />
    </spatial>
    <fixed name="torsion_h_1_81" stiffness="0.0427" springlength="0">
      <joint joint="square_1_82_rz" coef="1" />
      <joint joint="square_1_81_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_82" stiffness="19235.0" springlength="0">
      <site site="square_1_82_v0" />
      <site site="square_1_83_v2" />
    </spatial>
    <fixed name="torsion_h_1_82" stiffness="0.0427" springlength="0">
      <joint joint="square_1_83_rz" coef="1" />
      <joint joint="square_1_82_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_83" stiffness="19235.0" springlength="0">
      <site site="square_1_83_v0" />
      <site site="square_1_84_v2" />
    </spatial>
    <fixed name="torsion_h_1_83" stiffness="0.0427" springlength="0">
      <joint joint="square_1_84_rz" coef="1" />
      <joint joint="square_1_83_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_84" stiffness="19235.0" springlength="0">
      <site site="square_1_84_v0" />
      <site site="square_1_85_v2" />
    </spatial>
    <fixed name="torsion_h_1_84" stiffness="0.0427" springlength="0">
      <joint joint="square_1_85_rz" coef="1" />
      <joint joint="square_1_84_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_85" stiffness="19235.0" springlength="0">
      <site site="square_1_85_v0" />
      <site site="square_1_86_v2" />
    </spatial>
    <fixed name="torsion_h_1_85" stiffness="0.0427" springlength="0">
      <joint joint="square_1_86_rz" coef="1" />
      <joint joint="square_1_85_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_86" stiffness="19235.0" springlength="0">
      <site site="square_1_86_v0" />
      <site site="square_1_87_v2" />
    </spatial>
    <fixed name="torsion_h_1_86" stiffness="0.0427" springlength="0">
      <joint joint="square_1_87_rz" coef="1" />
      <joint joint="square_1_86_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_87" stiffness="19235.0" springlength="0">
      <site site="square_1_87_v0" />
      <site site="square_1_88_v2" />
    </spatial>
    <fixed name="torsion_h_1_87" stiffness="0.0427" springlength="0">
      <joint joint="square_1_88_rz" coef="1" />
      <joint joint="square_1_87_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_88" stiffness="19235.0" springlength="0">
      <site site="square_1_88_v0" />
      <site site="square_1_89_v2" />
    </spatial>
    <fixed name="torsion_h_1_88" stiffness="0.0427" springlength="0">
      <joint joint="square_1_89_rz" coef="1" />
      <joint joint="square_1_88_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_89" stiffness="19235.0" springlength="0">
      <site site="square_1_89_v0" />
      <site site="square_1_90_v2" />
    </spatial>
    <fixed name="torsion_h_1_89" stiffness="0.0427" springlength="0">
      <joint joint="square_1_90_rz" coef="1" />
      <joint joint="square_1_89_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_90" stiffness="19235.0" springlength="0">
      <site site="square_1_90_v0" />
      <site site="square_1_91_v2" />
    </spatial>
    <fixed name="torsion_h_1_90" stiffness="0.0427" springlength="0">
      <joint joint="square_1_91_rz" coef="1" />
      <joint joint="square_1_90_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_91" stiffness="19235.0" springlength="0">
      <site site="square_1_91_v0" />
      <site site="square_1_92_v2" />
    </spatial>
    <fixed name="torsion_h_1_91" stiffness="0.0427" springlength="0">
      <joint joint="square_1_92_rz" coef="1" />
      <joint joint="square_1_91_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_92" stiffness="19235.0" springlength="0">
      <site site="square_1_92_v0" />
      <site site="square_1_93_v2" />
    </spatial>
    <fixed name="torsion_h_1_92" stiffness="0.0427" springlength="0">
      <joint joint="square_1_93_rz" coef="1" />
      <joint joint="square_1_92_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_93" stiffness="19235.0" springlength="0">
      <site site="square_1_93_v0" />
      <site site="square_1_94_v2" />
    </spatial>
    <fixed name="torsion_h_1_93" stiffness="0.0427" springlength="0">
      <joint joint="square_1_94_rz" coef="1" />
      <joint joint="square_1_93_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_94" stiffness="19235.0" springlength="0">
      <site site="square_1_94_v0" />
      <site site="square_1_95_v2" />
    </spatial>
    <fixed name="torsion_h_1_94" stiffness="0.0427" springlength="0">
      <joint joint="square_1_95_rz" coef="1" />
      <joint joint="square_1_94_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_95" stiffness="19235.0" springlength="0">
      <site site="square_1_95_v0" />
      <site site="square_1_96_v2" />
    </spatial>
    <fixed name="torsion_h_1_95" stiffness="0.0427" springlength="0">
      <joint joint="square_1_96_rz" coef="1" />
      <joint joint="square_1_95_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_96" stiffness="19235.0" springlength="0">
      <site site="square_1_96_v0" />
      <site site="square_1_97_v2" />
    </spatial>
    <fixed name="torsion_h_1_96" stiffness="0.0427" springlength="0">
      <joint joint="square_1_97_rz" coef="1" />
      <joint joint="square_1_96_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_97" stiffness="19235.0" springlength="0">
      <site site="square_1_97_v0" />
      <site site="square_1_98_v2" />
    </spatial>
    <fixed name="torsion_h_1_97" stiffness="0.0427" springlength="0">
      <joint joint="square_1_98_rz" coef="1" />
      <joint joint="square_1_97_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_98" stiffness="19235.0" springlength="0">
      <site site="square_1_98_v0" />
      <site site="square_1_99_v2" />
    </spatial>
    <fixed name="torsion_h_1_98" stiffness="0.0427" springlength="0">
      <joint joint="square_1_99_rz" coef="1" />
      <joint joint="square_1_98_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_99" stiffness="19235.0" springlength="0">
      <site site="square_1_99_v0" />
      <site site="square_1_100_v2" />
    </spatial>
    <fixed name="torsion_h_1_99" stiffness="0.0427" springlength="0">
      <joint joint="square_1_100_rz" coef="1" />
      <joint joint="square_1_99_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_100" stiffness="19235.0" springlength="0">
      <site site="square_1_100_v0" />
      <site site="square_1_101_v2" />
    </spatial>
    <fixed name="torsion_h_1_100" stiffness="0.0427" springlength="0">
      <joint joint="square_1_101_rz" coef="1" />
      <joint joint="square_1_100_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_101" stiffness="19235.0" springlength="0">
      <site site="square_1_101_v0" />
      <site site="square_1_102_v2" />
    </spatial>
    <fixed name="torsion_h_1_101" stiffness="0.0427" springlength="0">
      <joint joint="square_1_102_rz" coef="1" />
      <joint joint="square_1_101_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_102" stiffness="19235.0" springlength="0">
      <site site="square_1_102_v0" />
      <site site="square_1_103_v2" />
    </spatial>
    <fixed name="torsion_h_1_102" stiffness="0.0427" springlength="0">
      <joint joint="square_1_103_rz" coef="1" />
      <joint joint="square_1_102_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_103" stiffness="19235.0" springlength="0">
      <site site="square_1_103_v0" />
      <site site="square_1_104_v2" />
    </spatial>
    <fixed name="torsion_h_1_103" stiffness="0.0427" springlength="0">
      <joint joint="square_1_104_rz" coef="1" />
      <joint joint="square_1_103_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_104" stiffness="19235.0" springlength="0">
      <site site="square_1_104_v0" />
      <site site="square_1_105_v2" />
    </spatial>
    <fixed name="torsion_h_1_104" stiffness="0.0427" springlength="0">
      <joint joint="square_1_105_rz" coef="1" />
      <joint joint="square_1_104_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_105" stiffness="19235.0" springlength="0">
      <site site="square_1_105_v0" />
      <site site="square_1_106_v2" />
    </spatial>
    <fixed name="torsion_h_1_105" stiffness="0.0427" springlength="0">
      <joint joint="square_1_106_rz" coef="1" />
      <joint joint="square_1_105_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_106" stiffness="19235.0" springlength="0">
      <site site="square_1_106_v0" />
      <site site="square_1_107_v2" />
    </spatial>
    <fixed name="torsion_h_1_106" stiffness="0.0427" springlength="0">
      <joint joint="square_1_107_rz" coef="1" />
      <joint joint="square_1_106_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_107" stiffness="19235.0" springlength="0">
      <site site="square_1_107_v0" />
      <site site="square_1_108_v2" />
    </spatial>
    <fixed name="torsion_h_1_107" stiffness="0.0427" springlength="0">
      <joint joint="square_1_108_rz" coef="1" />
      <joint joint="square_1_107_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_108" stiffness="19235.0" springlength="0">
      <site site="square_1_108_v0" />
      <site site="square_1_109_v2" />
    </spatial>
    <fixed name="torsion_h_1_108" stiffness="0.0427" springlength="0">
      <joint joint="square_1_109_rz" coef="1" />
      <joint joint="square_1_108_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_109" stiffness="19235.0" springlength="0">
      <site site="square_1_109_v0" />
      <site site="square_1_110_v2" />
    </spatial>
    <fixed name="torsion_h_1_109" stiffness="0.0427" springlength="0">
      <joint joint="square_1_110_rz" coef="1" />
      <joint joint="square_1_109_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_110" stiffness="19235.0" springlength="0">
      <site site="square_1_110_v0" />
      <site site="square_1_111_v2" />
    </spatial>
    <fixed name="torsion_h_1_110" stiffness="0.0427" springlength="0">
      <joint joint="square_1_111_rz" coef="1" />
      <joint joint="square_1_110_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_111" stiffness="19235.0" springlength="0">
      <site site="square_1_111_v0" />
      <site site="square_1_112_v2" />
    </spatial>
    <fixed name="torsion_h_1_111" stiffness="0.0427" springlength="0">
      <joint joint="square_1_112_rz" coef="1" />
      <joint joint="square_1_111_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_112" stiffness="19235.0" springlength="0">
      <site site="square_1_112_v0" />
      <site site="square_1_113_v2" />
    </spatial>
    <fixed name="torsion_h_1_112" stiffness="0.0427" springlength="0">
      <joint joint="square_1_113_rz" coef="1" />
      <joint joint="square_1_112_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_113" stiffness="19235.0" springlength="0">
      <site site="square_1_113_v0" />
      <site site="square_1_114_v2" />
    </spatial>
    <fixed name="torsion_h_1_113" stiffness="0.0427" springlength="0">
      <joint joint="square_1_114_rz" coef="1" />
      <joint joint="square_1_113_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_114" stiffness="19235.0" springlength="0">
      <site site="square_1_114_v0" />
      <site site="square_1_115_v2" />
    </spatial>
    <fixed name="torsion_h_1_114" stiffness="0.0427" springlength="0">
      <joint joint="square_1_115_rz" coef="1" />
      <joint joint="square_1_114_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_115" stiffness="19235.0" springlength="0">
      <site site="square_1_115_v0" />
      <site site="square_1_116_v2" />
    </spatial>
    <fixed name="torsion_h_1_115" stiffness="0.0427" springlength="0">
      <joint joint="square_1_116_rz" coef="1" />
      <joint joint="square_1_115_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_116" stiffness="19235.0" springlength="0">
      <site site="square_1_116_v0" />
      <site site="square_1_117_v2" />
    </spatial>
    <fixed name="torsion_h_1_116" stiffness="0.0427" springlength="0">
      <joint joint="square_1_117_rz" coef="1" />
      <joint joint="square_1_116_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_117" stiffness="19235.0" springlength="0">
      <site site="square_1_117_v0" />
      <site site="square_1_118_v2" />
    </spatial>
    <fixed name="torsion_h_1_117" stiffness="0.0427" springlength="0">
      <joint joint="square_1_118_rz" coef="1" />
      <joint joint="square_1_117_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_118" stiffness="19235.0" springlength="0">
      <site site="square_1_118_v0" />
      <site site="square_1_119_v2" />
    </spatial>
    <fixed name="torsion_h_1_118" stiffness="0.0427" springlength="0">
      <joint joint="square_1_119_rz" coef="1" />
      <joint joint="square_1_118_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_119" stiffness="19235.0" springlength="0">
      <site site="square_1_119_v0" />
      <site site="square_1_120_v2" />
    </spatial>
    <fixed name="torsion_h_1_119" stiffness="0.0427" springlength="0">
      <joint joint="square_1_120_rz" coef="1" />
      <joint joint="square_1_119_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_120" stiffness="19235.0" springlength="0">
      <site site="square_1_120_v0" />
      <site site="square_1_121_v2" />
    </spatial>
    <fixed name="torsion_h_1_120" stiffness="0.0427" springlength="0">
      <joint joint="square_1_121_rz" coef="1" />
      <joint joint="square_1_120_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_121" stiffness="19235.0" springlength="0">
      <site site="square_1_121_v0" />
      <site site="square_1_122_v2" />
    </spatial>
    <fixed name="torsion_h_1_121" stiffness="0.0427" springlength="0">
      <joint joint="square_1_122_rz" coef="1" />
      <joint joint="square_1_121_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_122" stiffness="19235.0" springlength="0">
      <site site="square_1_122_v0" />
      <site site="square_1_123_v2" />
    </spatial>
    <fixed name="torsion_h_1_122" stiffness="0.0427" springlength="0">
      <joint joint="square_1_123_rz" coef="1" />
      <joint joint="square_1_122_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_123" stiffness="19235.0" springlength="0">
      <site site="square_1_123_v0" />
      <site site="square_1_124_v2" />
    </spatial>
    <fixed name="torsion_h_1_123" stiffness="0.0427" springlength="0">
      <joint joint="square_1_124_rz" coef="1" />
      <joint joint="square_1_123_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_124" stiffness="19235.0" springlength="0">
      <site site="square_1_124_v0" />
      <site site="square_1_125_v2" />
    </spatial>
    <fixed name="torsion_h_1_124" stiffness="0.0427" springlength="0">
      <joint joint="square_1_125_rz" coef="1" />
      <joint joint="square_1_124_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_125" stiffness="19235.0" springlength="0">
      <site site="square_1_125_v0" />
      <site site="square_1_126_v2" />
    </spatial>
    <fixed name="torsion_h_1_125" stiffness="0.0427" springlength="0">
      <joint joint="square_1_126_rz" coef="1" />
      <joint joint="square_1_125_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_126" stiffness="19235.0" springlength="0">
      <site site="square_1_126_v0" />
      <site site="square_1_127_v2" />
    </spatial>
    <fixed name="torsion_h_1_126" stiffness="0.0427" springlength="0">
      <joint joint="square_1_127_rz" coef="1" />
      <joint joint="square_1_126_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_127" stiffness="19235.0" springlength="0">
      <site site="square_1_127_v0" />
      <site site="square_1_128_v2" />
    </spatial>
    <fixed name="torsion_h_1_127" stiffness="0.0427" springlength="0">
      <joint joint="square_1_128_rz" coef="1" />
      <joint joint="square_1_127_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_128" stiffness="19235.0" springlength="0">
      <site site="square_1_128_v0" />
      <site site="square_1_129_v2" />
    </spatial>
    <fixed name="torsion_h_1_128" stiffness="0.0427" springlength="0">
      <joint joint="square_1_129_rz" coef="1" />
      <joint joint="square_1_128_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_129" stiffness="19235.0" springlength="0">
      <site site="square_1_129_v0" />
      <site site="square_1_130_v2" />
    </spatial>
    <fixed name="torsion_h_1_129" stiffness="0.0427" springlength="0">
      <joint joint="square_1_130_rz" coef="1" />
      <joint joint="square_1_129_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_130" stiffness="19235.0" springlength="0">
      <site site="square_1_130_v0" />
      <site site="square_1_131_v2" />
    </spatial>
    <fixed name="torsion_h_1_130" stiffness="0.0427" springlength="0">
      <joint joint="square_1_131_rz" coef="1" />
      <joint joint="square_1_130_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_131" stiffness="19235.0" springlength="0">
      <site site="square_1_131_v0" />
      <site site="square_1_132_v2" />
    </spatial>
    <fixed name="torsion_h_1_131" stiffness="0.0427" springlength="0">
      <joint joint="square_1_132_rz" coef="1" />
      <joint joint="square_1_131_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_132" stiffness="19235.0" springlength="0">
      <site site="square_1_132_v0" />
      <site site="square_1_133_v2" />
    </spatial>
    <fixed name="torsion_h_1_132" stiffness="0.0427" springlength="0">
      <joint joint="square_1_133_rz" coef="1" />
      <joint joint="square_1_132_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_133" stiffness="19235.0" springlength="0">
      <site site="square_1_133_v0" />
      <site site="square_1_134_v2" />
    </spatial>
    <fixed name="torsion_h_1_133" stiffness="0.0427" springlength="0">
      <joint joint="square_1_134_rz" coef="1" />
      <joint joint="square_1_133_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_134" stiffness="19235.0" springlength="0">
      <site site="square_1_134_v0" />
      <site site="square_1_135_v2" />
    </spatial>
    <fixed name="torsion_h_1_134" stiffness="0.0427" springlength="0">
      <joint joint="square_1_135_rz" coef="1" />
      <joint joint="square_1_134_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_135" stiffness="19235.0" springlength="0">
      <site site="square_1_135_v0" />
      <site site="square_1_136_v2" />
    </spatial>
    <fixed name="torsion_h_1_135" stiffness="0.0427" springlength="0">
      <joint joint="square_1_136_rz" coef="1" />
      <joint joint="square_1_135_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_136" stiffness="19235.0" springlength="0">
      <site site="square_1_136_v0" />
      <site site="square_1_137_v2" />
    </spatial>
    <fixed name="torsion_h_1_136" stiffness="0.0427" springlength="0">
      <joint joint="square_1_137_rz" coef="1" />
      <joint joint="square_1_136_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_137" stiffness="19235.0" springlength="0">
      <site site="square_1_137_v0" />
      <site site="square_1_138_v2" />
    </spatial>
    <fixed name="torsion_h_1_137" stiffness="0.0427" springlength="0">
      <joint joint="square_1_138_rz" coef="1" />
      <joint joint="square_1_137_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_138" stiffness="19235.0" springlength="0">
      <site site="square_1_138_v0" />
      <site site="square_1_139_v2" />
    </spatial>
    <fixed name="torsion_h_1_138" stiffness="0.0427" springlength="0">
      <joint joint="square_1_139_rz" coef="1" />
      <joint joint="square_1_138_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_139" stiffness="19235.0" springlength="0">
      <site site="square_1_139_v0" />
      <site site="square_1_140_v2" />
    </spatial>
    <fixed name="torsion_h_1_139" stiffness="0.0427" springlength="0">
      <joint joint="square_1_140_rz" coef="1" />
      <joint joint="square_1_139_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_140" stiffness="19235.0" springlength="0">
      <site site="square_1_140_v0" />
      <site site="square_1_141_v2" />
    </spatial>
    <fixed name="torsion_h_1_140" stiffness="0.0427" springlength="0">
      <joint joint="square_1_141_rz" coef="1" />
      <joint joint="square_1_140_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_141" stiffness="19235.0" springlength="0">
      <site site="square_1_141_v0" />
      <site site="square_1_142_v2" />
    </spatial>
    <fixed name="torsion_h_1_141" stiffness="0.0427" springlength="0">
      <joint joint="square_1_142_rz" coef="1" />
      <joint joint="square_1_141_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_142" stiffness="19235.0" springlength="0">
      <site site="square_1_142_v0" />
      <site site="square_1_143_v2" />
    </spatial>
    <fixed name="torsion_h_1_142" stiffness="0.0427" springlength="0">
      <joint joint="square_1_143_rz" coef="1" />
      <joint joint="square_1_142_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_143" stiffness="19235.0" springlength="0">
      <site site="square_1_143_v0" />
      <site site="square_1_144_v2" />
    </spatial>
    <fixed name="torsion_h_1_143" stiffness="0.0427" springlength="0">
      <joint joint="square_1_144_rz" coef="1" />
      <joint joint="square_1_143_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_144" stiffness="19235.0" springlength="0">
      <site site="square_1_144_v0" />
      <site site="square_1_145_v2" />
    </spatial>
    <fixed name="torsion_h_1_144" stiffness="0.0427" springlength="0">
      <joint joint="square_1_145_rz" coef="1" />
      <joint joint="square_1_144_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_145" stiffness="19235.0" springlength="0">
      <site site="square_1_145_v0" />
      <site site="square_1_146_v2" />
    </spatial>
    <fixed name="torsion_h_1_145" stiffness="0.0427" springlength="0">
      <joint joint="square_1_146_rz" coef="1" />
      <joint joint="square_1_145_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_146" stiffness="19235.0" springlength="0">
      <site site="square_1_146_v0" />
      <site site="square_1_147_v2" />
    </spatial>
    <fixed name="torsion_h_1_146" stiffness="0.0427" springlength="0">
      <joint joint="square_1_147_rz" coef="1" />
      <joint joint="square_1_146_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_147" stiffness="19235.0" springlength="0">
      <site site="square_1_147_v0" />
      <site site="square_1_148_v2" />
    </spatial>
    <fixed name="torsion_h_1_147" stiffness="0.0427" springlength="0">
      <joint joint="square_1_148_rz" coef="1" />
      <joint joint="square_1_147_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_148" stiffness="19235.0" springlength="0">
      <site site="square_1_148_v0" />
      <site site="square_1_149_v2" />
    </spatial>
    <fixed name="torsion_h_1_148" stiffness="0.0427" springlength="0">
      <joint joint="square_1_149_rz" coef="1" />
      <joint joint="square_1_148_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_149" stiffness="19235.0" springlength="0">
      <site site="square_1_149_v0" />
      <site site="square_1_150_v2" />
    </spatial>
    <fixed name="torsion_h_1_149" stiffness="0.0427" springlength="0">
      <joint joint="square_1_150_rz" coef="1" />
      <joint joint="square_1_149_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_150" stiffness="19235.0" springlength="0">
      <site site="square_1_150_v0" />
      <site site="square_1_151_v2" />
    </spatial>
    <fixed name="torsion_h_1_150" stiffness="0.0427" springlength="0">
      <joint joint="square_1_151_rz" coef="1" />
      <joint joint="square_1_150_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_151" stiffness="19235.0" springlength="0">
      <site site="square_1_151_v0" />
      <site site="square_1_152_v2" />
    </spatial>
    <fixed name="torsion_h_1_151" stiffness="0.0427" springlength="0">
      <joint joint="square_1_152_rz" coef="1" />
      <joint joint="square_1_151_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_152" stiffness="19235.0" springlength="0">
      <site site="square_1_152_v0" />
      <site site="square_1_153_v2" />
    </spatial>
    <fixed name="torsion_h_1_152" stiffness="0.0427" springlength="0">
      <joint joint="square_1_153_rz" coef="1" />
      <joint joint="square_1_152_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_153" stiffness="19235.0" springlength="0">
      <site site="square_1_153_v0" />
      <site site="square_1_154_v2" />
    </spatial>
    <fixed name="torsion_h_1_153" stiffness="0.0427" springlength="0">
      <joint joint="square_1_154_rz" coef="1" />
      <joint joint="square_1_153_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_154" stiffness="19235.0" springlength="0">
      <site site="square_1_154_v0" />
      <site site="square_1_155_v2" />
    </spatial>
    <fixed name="torsion_h_1_154" stiffness="0.0427" springlength="0">
      <joint joint="square_1_155_rz" coef="1" />
      <joint joint="square_1_154_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_155" stiffness="19235.0" springlength="0">
      <site site="square_1_155_v0" />
      <site site="square_1_156_v2" />
    </spatial>
    <fixed name="torsion_h_1_155" stiffness="0.0427" springlength="0">
      <joint joint="square_1_156_rz" coef="1" />
      <joint joint="square_1_155_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_156" stiffness="19235.0" springlength="0">
      <site site="square_1_156_v0" />
      <site site="square_1_157_v2" />
    </spatial>
    <fixed name="torsion_h_1_156" stiffness="0.0427" springlength="0">
      <joint joint="square_1_157_rz" coef="1" />
      <joint joint="square_1_156_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_157" stiffness="19235.0" springlength="0">
      <site site="square_1_157_v0" />
      <site site="square_1_158_v2" />
    </spatial>
    <fixed name="torsion_h_1_157" stiffness="0.0427" springlength="0">
      <joint joint="square_1_158_rz" coef="1" />
      <joint joint="square_1_157_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_1_158" stiffness="19235.0" springlength="0">
      <site site="square_1_158_v0" />
      <site site="square_1_159_v2" />
    </spatial>
    <fixed name="torsion_h_1_158" stiffness="0.0427" springlength="0">
      <joint joint="square_1_159_rz" coef="1" />
      <joint joint="square_1_158_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_0" stiffness="38470.0" springlength="0">
      <site site="square_0_0_v1" />
      <site site="square_1_0_v3" />
    </spatial>
    <fixed name="torsion_v_0_0" stiffness="0.0854" springlength="0">
      <joint joint="square_1_0_rz" coef="1" />
      <joint joint="square_0_0_rz" coef="-1" />
    </fixed>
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
    <spatial name="spring_v_0_40" stiffness="38470.0" springlength="0">
      <site site="square_0_40_v1" />
      <site site="square_1_40_v3" />
    </spatial>
    <fixed name="torsion_v_0_40" stiffness="0.0854" springlength="0">
      <joint joint="square_1_40_rz" coef="1" />
      <joint joint="square_0_40_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_41" stiffness="38470.0" springlength="0">
      <site site="square_0_41_v1" />
      <site site="square_1_41_v3" />
    </spatial>
    <fixed name="torsion_v_0_41" stiffness="0.0854" springlength="0">
      <joint joint="square_1_41_rz" coef="1" />
      <joint joint="square_0_41_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_42" stiffness="38470.0" springlength="0">
      <site site="square_0_42_v1" />
      <site site="square_1_42_v3" />
    </spatial>
    <fixed name="torsion_v_0_42" stiffness="0.0854" springlength="0">
      <joint joint="square_1_42_rz" coef="1" />
      <joint joint="square_0_42_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_43" stiffness="38470.0" springlength="0">
      <site site="square_0_43_v1" />
      <site site="square_1_43_v3" />
    </spatial>
    <fixed name="torsion_v_0_43" stiffness="0.0854" springlength="0">
      <joint joint="square_1_43_rz" coef="1" />
      <joint joint="square_0_43_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_44" stiffness="38470.0" springlength="0">
      <site site="square_0_44_v1" />
      <site site="square_1_44_v3" />
    </spatial>
    <fixed name="torsion_v_0_44" stiffness="0.0854" springlength="0">
      <joint joint="square_1_44_rz" coef="1" />
      <joint joint="square_0_44_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_45" stiffness="38470.0" springlength="0">
      <site site="square_0_45_v1" />
      <site site="square_1_45_v3" />
    </spatial>
    <fixed name="torsion_v_0_45" stiffness="0.0854" springlength="0">
      <joint joint="square_1_45_rz" coef="1" />
      <joint joint="square_0_45_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_46" stiffness="38470.0" springlength="0">
      <site site="square_0_46_v1" />
      <site site="square_1_46_v3" />
    </spatial>
    <fixed name="torsion_v_0_46" stiffness="0.0854" springlength="0">
      <joint joint="square_1_46_rz" coef="1" />
      <joint joint="square_0_46_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_47" stiffness="38470.0" springlength="0">
      <site site="square_0_47_v1" />
      <site site="square_1_47_v3" />
    </spatial>
    <fixed name="torsion_v_0_47" stiffness="0.0854" springlength="0">
      <joint joint="square_1_47_rz" coef="1" />
      <joint joint="square_0_47_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_48" stiffness="38470.0" springlength="0">
      <site site="square_0_48_v1" />
      <site site="square_1_48_v3" />
    </spatial>
    <fixed name="torsion_v_0_48" stiffness="0.0854" springlength="0">
      <joint joint="square_1_48_rz" coef="1" />
      <joint joint="square_0_48_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_49" stiffness="38470.0" springlength="0">
      <site site="square_0_49_v1" />
      <site site="square_1_49_v3" />
    </spatial>
    <fixed name="torsion_v_0_49" stiffness="0.0854" springlength="0">
      <joint joint="square_1_49_rz" coef="1" />
      <joint joint="square_0_49_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_50" stiffness="38470.0" springlength="0">
      <site site="square_0_50_v1" />
      <site site="square_1_50_v3" />
    </spatial>
    <fixed name="torsion_v_0_50" stiffness="0.0854" springlength="0">
      <joint joint="square_1_50_rz" coef="1" />
      <joint joint="square_0_50_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_51" stiffness="38470.0" springlength="0">
      <site site="square_0_51_v1" />
      <site site="square_1_51_v3" />
    </spatial>
    <fixed name="torsion_v_0_51" stiffness="0.0854" springlength="0">
      <joint joint="square_1_51_rz" coef="1" />
      <joint joint="square_0_51_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_52" stiffness="38470.0" springlength="0">
      <site site="square_0_52_v1" />
      <site site="square_1_52_v3" />
    </spatial>
    <fixed name="torsion_v_0_52" stiffness="0.0854" springlength="0">
      <joint joint="square_1_52_rz" coef="1" />
      <joint joint="square_0_52_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_53" stiffness="38470.0" springlength="0">
      <site site="square_0_53_v1" />
      <site site="square_1_53_v3" />
    </spatial>
    <fixed name="torsion_v_0_53" stiffness="0.0854" springlength="0">
      <joint joint="square_1_53_rz" coef="1" />
      <joint joint="square_0_53_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_54" stiffness="38470.0" springlength="0">
      <site site="square_0_54_v1" />
      <site site="square_1_54_v3" />
    </spatial>
    <fixed name="torsion_v_0_54" stiffness="0.0854" springlength="0">
      <joint joint="square_1_54_rz" coef="1" />
      <joint joint="square_0_54_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_55" stiffness="38470.0" springlength="0">
      <site site="square_0_55_v1" />
      <site site="square_1_55_v3" />
    </spatial>
    <fixed name="torsion_v_0_55" stiffness="0.0854" springlength="0">
      <joint joint="square_1_55_rz" coef="1" />
      <joint joint="square_0_55_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_56" stiffness="38470.0" springlength="0">
      <site site="square_0_56_v1" />
      <site site="square_1_56_v3" />
    </spatial>
    <fixed name="torsion_v_0_56" stiffness="0.0854" springlength="0">
      <joint joint="square_1_56_rz" coef="1" />
      <joint joint="square_0_56_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_57" stiffness="38470.0" springlength="0">
      <site site="square_0_57_v1" />
      <site site="square_1_57_v3" />
    </spatial>
    <fixed name="torsion_v_0_57" stiffness="0.0854" springlength="0">
      <joint joint="square_1_57_rz" coef="1" />
      <joint joint="square_0_57_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_58" stiffness="38470.0" springlength="0">
      <site site="square_0_58_v1" />
      <site site="square_1_58_v3" />
    </spatial>
    <fixed name="torsion_v_0_58" stiffness="0.0854" springlength="0">
      <joint joint="square_1_58_rz" coef="1" />
      <joint joint="square_0_58_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_59" stiffness="38470.0" springlength="0">
      <site site="square_0_59_v1" />
      <site site="square_1_59_v3" />
    </spatial>
    <fixed name="torsion_v_0_59" stiffness="0.0854" springlength="0">
      <joint joint="square_1_59_rz" coef="1" />
      <joint joint="square_0_59_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_60" stiffness="38470.0" springlength="0">
      <site site="square_0_60_v1" />
      <site site="square_1_60_v3" />
    </spatial>
    <fixed name="torsion_v_0_60" stiffness="0.0854" springlength="0">
      <joint joint="square_1_60_rz" coef="1" />
      <joint joint="square_0_60_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_61" stiffness="38470.0" springlength="0">
      <site site="square_0_61_v1" />
      <site site="square_1_61_v3" />
    </spatial>
    <fixed name="torsion_v_0_61" stiffness="0.0854" springlength="0">
      <joint joint="square_1_61_rz" coef="1" />
      <joint joint="square_0_61_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_62" stiffness="38470.0" springlength="0">
      <site site="square_0_62_v1" />
      <site site="square_1_62_v3" />
    </spatial>
    <fixed name="torsion_v_0_62" stiffness="0.0854" springlength="0">
      <joint joint="square_1_62_rz" coef="1" />
      <joint joint="square_0_62_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_63" stiffness="38470.0" springlength="0">
      <site site="square_0_63_v1" />
      <site site="square_1_63_v3" />
    </spatial>
    <fixed name="torsion_v_0_63" stiffness="0.0854" springlength="0">
      <joint joint="square_1_63_rz" coef="1" />
      <joint joint="square_0_63_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_64" stiffness="38470.0" springlength="0">
      <site site="square_0_64_v1" />
      <site site="square_1_64_v3" />
    </spatial>
    <fixed name="torsion_v_0_64" stiffness="0.0854" springlength="0">
      <joint joint="square_1_64_rz" coef="1" />
      <joint joint="square_0_64_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_65" stiffness="38470.0" springlength="0">
      <site site="square_0_65_v1" />
      <site site="square_1_65_v3" />
    </spatial>
    <fixed name="torsion_v_0_65" stiffness="0.0854" springlength="0">
      <joint joint="square_1_65_rz" coef="1" />
      <joint joint="square_0_65_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_66" stiffness="38470.0" springlength="0">
      <site site="square_0_66_v1" />
      <site site="square_1_66_v3" />
    </spatial>
    <fixed name="torsion_v_0_66" stiffness="0.0854" springlength="0">
      <joint joint="square_1_66_rz" coef="1" />
      <joint joint="square_0_66_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_67" stiffness="38470.0" springlength="0">
      <site site="square_0_67_v1" />
      <site site="square_1_67_v3" />
    </spatial>
    <fixed name="torsion_v_0_67" stiffness="0.0854" springlength="0">
      <joint joint="square_1_67_rz" coef="1" />
      <joint joint="square_0_67_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_68" stiffness="38470.0" springlength="0">
      <site site="square_0_68_v1" />
      <site site="square_1_68_v3" />
    </spatial>
    <fixed name="torsion_v_0_68" stiffness="0.0854" springlength="0">
      <joint joint="square_1_68_rz" coef="1" />
      <joint joint="square_0_68_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_69" stiffness="38470.0" springlength="0">
      <site site="square_0_69_v1" />
      <site site="square_1_69_v3" />
    </spatial>
    <fixed name="torsion_v_0_69" stiffness="0.0854" springlength="0">
      <joint joint="square_1_69_rz" coef="1" />
      <joint joint="square_0_69_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_70" stiffness="38470.0" springlength="0">
      <site site="square_0_70_v1" />
      <site site="square_1_70_v3" />
    </spatial>
    <fixed name="torsion_v_0_70" stiffness="0.0854" springlength="0">
      <joint joint="square_1_70_rz" coef="1" />
      <joint joint="square_0_70_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_71" stiffness="38470.0" springlength="0">
      <site site="square_0_71_v1" />
      <site site="square_1_71_v3" />
    </spatial>
    <fixed name="torsion_v_0_71" stiffness="0.0854" springlength="0">
      <joint joint="square_1_71_rz" coef="1" />
      <joint joint="square_0_71_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_72" stiffness="38470.0" springlength="0">
      <site site="square_0_72_v1" />
      <site site="square_1_72_v3" />
    </spatial>
    <fixed name="torsion_v_0_72" stiffness="0.0854" springlength="0">
      <joint joint="square_1_72_rz" coef="1" />
      <joint joint="square_0_72_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_73" stiffness="38470.0" springlength="0">
      <site site="square_0_73_v1" />
      <site site="square_1_73_v3" />
    </spatial>
    <fixed name="torsion_v_0_73" stiffness="0.0854" springlength="0">
      <joint joint="square_1_73_rz" coef="1" />
      <joint joint="square_0_73_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_74" stiffness="38470.0" springlength="0">
      <site site="square_0_74_v1" />
      <site site="square_1_74_v3" />
    </spatial>
    <fixed name="torsion_v_0_74" stiffness="0.0854" springlength="0">
      <joint joint="square_1_74_rz" coef="1" />
      <joint joint="square_0_74_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_75" stiffness="38470.0" springlength="0">
      <site site="square_0_75_v1" />
      <site site="square_1_75_v3" />
    </spatial>
    <fixed name="torsion_v_0_75" stiffness="0.0854" springlength="0">
      <joint joint="square_1_75_rz" coef="1" />
      <joint joint="square_0_75_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_76" stiffness="38470.0" springlength="0">
      <site site="square_0_76_v1" />
      <site site="square_1_76_v3" />
    </spatial>
    <fixed name="torsion_v_0_76" stiffness="0.0854" springlength="0">
      <joint joint="square_1_76_rz" coef="1" />
      <joint joint="square_0_76_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_77" stiffness="38470.0" springlength="0">
      <site site="square_0_77_v1" />
      <site site="square_1_77_v3" />
    </spatial>
    <fixed name="torsion_v_0_77" stiffness="0.0854" springlength="0">
      <joint joint="square_1_77_rz" coef="1" />
      <joint joint="square_0_77_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_78" stiffness="38470.0" springlength="0">
      <site site="square_0_78_v1" />
      <site site="square_1_78_v3" />
    </spatial>
    <fixed name="torsion_v_0_78" stiffness="0.0854" springlength="0">
      <joint joint="square_1_78_rz" coef="1" />
      <joint joint="square_0_78_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_79" stiffness="38470.0" springlength="0">
      <site site="square_0_79_v1" />
      <site site="square_1_79_v3" />
    </spatial>
    <fixed name="torsion_v_0_79" stiffness="0.0854" springlength="0">
      <joint joint="square_1_79_rz" coef="1" />
      <joint joint="square_0_79_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_80" stiffness="38470.0" springlength="0">
      <site site="square_0_80_v1" />
      <site site="square_1_80_v3" />
    </spatial>
    <fixed name="torsion_v_0_80" stiffness="0.0854" springlength="0">
      <joint joint="square_1_80_rz" coef="1" />
      <joint joint="square_0_80_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_81" stiffness="38470.0" springlength="0">
      <site site="square_0_81_v1" />
      <site site="square_1_81_v3" />
    </spatial>
    <fixed name="torsion_v_0_81" stiffness="0.0854" springlength="0">
      <joint joint="square_1_81_rz" coef="1" />
      <joint joint="square_0_81_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_82" stiffness="38470.0" springlength="0">
      <site site="square_0_82_v1" />
      <site site="square_1_82_v3" />
    </spatial>
    <fixed name="torsion_v_0_82" stiffness="0.0854" springlength="0">
      <joint joint="square_1_82_rz" coef="1" />
      <joint joint="square_0_82_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_83" stiffness="38470.0" springlength="0">
      <site site="square_0_83_v1" />
      <site site="square_1_83_v3" />
    </spatial>
    <fixed name="torsion_v_0_83" stiffness="0.0854" springlength="0">
      <joint joint="square_1_83_rz" coef="1" />
      <joint joint="square_0_83_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_84" stiffness="38470.0" springlength="0">
      <site site="square_0_84_v1" />
      <site site="square_1_84_v3" />
    </spatial>
    <fixed name="torsion_v_0_84" stiffness="0.0854" springlength="0">
      <joint joint="square_1_84_rz" coef="1" />
      <joint joint="square_0_84_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_85" stiffness="38470.0" springlength="0">
      <site site="square_0_85_v1" />
      <site site="square_1_85_v3" />
    </spatial>
    <fixed name="torsion_v_0_85" stiffness="0.0854" springlength="0">
      <joint joint="square_1_85_rz" coef="1" />
      <joint joint="square_0_85_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_86" stiffness="38470.0" springlength="0">
      <site site="square_0_86_v1" />
      <site site="square_1_86_v3" />
    </spatial>
    <fixed name="torsion_v_0_86" stiffness="0.0854" springlength="0">
      <joint joint="square_1_86_rz" coef="1" />
      <joint joint="square_0_86_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_87" stiffness="38470.0" springlength="0">
      <site site="square_0_87_v1" />
      <site site="square_1_87_v3" />
    </spatial>
    <fixed name="torsion_v_0_87" stiffness="0.0854" springlength="0">
      <joint joint="square_1_87_rz" coef="1" />
      <joint joint="square_0_87_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_88" stiffness="38470.0" springlength="0">
      <site site="square_0_88_v1" />
      <site site="square_1_88_v3" />
    </spatial>
    <fixed name="torsion_v_0_88" stiffness="0.0854" springlength="0">
      <joint joint="square_1_88_rz" coef="1" />
      <joint joint="square_0_88_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_89" stiffness="38470.0" springlength="0">
      <site site="square_0_89_v1" />
      <site site="square_1_89_v3" />
    </spatial>
    <fixed name="torsion_v_0_89" stiffness="0.0854" springlength="0">
      <joint joint="square_1_89_rz" coef="1" />
      <joint joint="square_0_89_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_90" stiffness="38470.0" springlength="0">
      <site site="square_0_90_v1" />
      <site site="square_1_90_v3" />
    </spatial>
    <fixed name="torsion_v_0_90" stiffness="0.0854" springlength="0">
      <joint joint="square_1_90_rz" coef="1" />
      <joint joint="square_0_90_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_91" stiffness="38470.0" springlength="0">
      <site site="square_0_91_v1" />
      <site site="square_1_91_v3" />
    </spatial>
    <fixed name="torsion_v_0_91" stiffness="0.0854" springlength="0">
      <joint joint="square_1_91_rz" coef="1" />
      <joint joint="square_0_91_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_92" stiffness="38470.0" springlength="0">
      <site site="square_0_92_v1" />
      <site site="square_1_92_v3" />
    </spatial>
    <fixed name="torsion_v_0_92" stiffness="0.0854" springlength="0">
      <joint joint="square_1_92_rz" coef="1" />
      <joint joint="square_0_92_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_93" stiffness="38470.0" springlength="0">
      <site site="square_0_93_v1" />
      <site site="square_1_93_v3" />
    </spatial>
    <fixed name="torsion_v_0_93" stiffness="0.0854" springlength="0">
      <joint joint="square_1_93_rz" coef="1" />
      <joint joint="square_0_93_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_94" stiffness="38470.0" springlength="0">
      <site site="square_0_94_v1" />
      <site site="square_1_94_v3" />
    </spatial>
    <fixed name="torsion_v_0_94" stiffness="0.0854" springlength="0">
      <joint joint="square_1_94_rz" coef="1" />
      <joint joint="square_0_94_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_95" stiffness="38470.0" springlength="0">
      <site site="square_0_95_v1" />
      <site site="square_1_95_v3" />
    </spatial>
    <fixed name="torsion_v_0_95" stiffness="0.0854" springlength="0">
      <joint joint="square_1_95_rz" coef="1" />
      <joint joint="square_0_95_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_96" stiffness="38470.0" springlength="0">
      <site site="square_0_96_v1" />
      <site site="square_1_96_v3" />
    </spatial>
    <fixed name="torsion_v_0_96" stiffness="0.0854" springlength="0">
      <joint joint="square_1_96_rz" coef="1" />
      <joint joint="square_0_96_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_97" stiffness="38470.0" springlength="0">
      <site site="square_0_97_v1" />
      <site site="square_1_97_v3" />
    </spatial>
    <fixed name="torsion_v_0_97" stiffness="0.0854" springlength="0">
      <joint joint="square_1_97_rz" coef="1" />
      <joint joint="square_0_97_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_98" stiffness="38470.0" springlength="0">
      <site site="square_0_98_v1" />
      <site site="square_1_98_v3" />
    </spatial>
    <fixed name="torsion_v_0_98" stiffness="0.0854" springlength="0">
      <joint joint="square_1_98_rz" coef="1" />
      <joint joint="square_0_98_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_99" stiffness="38470.0" springlength="0">
      <site site="square_0_99_v1" />
      <site site="square_1_99_v3" />
    </spatial>
    <fixed name="torsion_v_0_99" stiffness="0.0854" springlength="0">
      <joint joint="square_1_99_rz" coef="1" />
      <joint joint="square_0_99_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_100" stiffness="38470.0" springlength="0">
      <site site="square_0_100_v1" />
      <site site="square_1_100_v3" />
    </spatial>
    <fixed name="torsion_v_0_100" stiffness="0.0854" springlength="0">
      <joint joint="square_1_100_rz" coef="1" />
      <joint joint="square_0_100_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_101" stiffness="38470.0" springlength="0">
      <site site="square_0_101_v1" />
      <site site="square_1_101_v3" />
    </spatial>
    <fixed name="torsion_v_0_101" stiffness="0.0854" springlength="0">
      <joint joint="square_1_101_rz" coef="1" />
      <joint joint="square_0_101_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_102" stiffness="38470.0" springlength="0">
      <site site="square_0_102_v1" />
      <site site="square_1_102_v3" />
    </spatial>
    <fixed name="torsion_v_0_102" stiffness="0.0854" springlength="0">
      <joint joint="square_1_102_rz" coef="1" />
      <joint joint="square_0_102_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_103" stiffness="38470.0" springlength="0">
      <site site="square_0_103_v1" />
      <site site="square_1_103_v3" />
    </spatial>
    <fixed name="torsion_v_0_103" stiffness="0.0854" springlength="0">
      <joint joint="square_1_103_rz" coef="1" />
      <joint joint="square_0_103_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_104" stiffness="38470.0" springlength="0">
      <site site="square_0_104_v1" />
      <site site="square_1_104_v3" />
    </spatial>
    <fixed name="torsion_v_0_104" stiffness="0.0854" springlength="0">
      <joint joint="square_1_104_rz" coef="1" />
      <joint joint="square_0_104_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_105" stiffness="38470.0" springlength="0">
      <site site="square_0_105_v1" />
      <site site="square_1_105_v3" />
    </spatial>
    <fixed name="torsion_v_0_105" stiffness="0.0854" springlength="0">
      <joint joint="square_1_105_rz" coef="1" />
      <joint joint="square_0_105_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_106" stiffness="38470.0" springlength="0">
      <site site="square_0_106_v1" />
      <site site="square_1_106_v3" />
    </spatial>
    <fixed name="torsion_v_0_106" stiffness="0.0854" springlength="0">
      <joint joint="square_1_106_rz" coef="1" />
      <joint joint="square_0_106_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_107" stiffness="38470.0" springlength="0">
      <site site="square_0_107_v1" />
      <site site="square_1_107_v3" />
    </spatial>
    <fixed name="torsion_v_0_107" stiffness="0.0854" springlength="0">
      <joint joint="square_1_107_rz" coef="1" />
      <joint joint="square_0_107_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_108" stiffness="38470.0" springlength="0">
      <site site="square_0_108_v1" />
      <site site="square_1_108_v3" />
    </spatial>
    <fixed name="torsion_v_0_108" stiffness="0.0854" springlength="0">
      <joint joint="square_1_108_rz" coef="1" />
      <joint joint="square_0_108_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_109" stiffness="38470.0" springlength="0">
      <site site="square_0_109_v1" />
      <site site="square_1_109_v3" />
    </spatial>
    <fixed name="torsion_v_0_109" stiffness="0.0854" springlength="0">
      <joint joint="square_1_109_rz" coef="1" />
      <joint joint="square_0_109_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_110" stiffness="38470.0" springlength="0">
      <site site="square_0_110_v1" />
      <site site="square_1_110_v3" />
    </spatial>
    <fixed name="torsion_v_0_110" stiffness="0.0854" springlength="0">
      <joint joint="square_1_110_rz" coef="1" />
      <joint joint="square_0_110_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_111" stiffness="38470.0" springlength="0">
      <site site="square_0_111_v1" />
      <site site="square_1_111_v3" />
    </spatial>
    <fixed name="torsion_v_0_111" stiffness="0.0854" springlength="0">
      <joint joint="square_1_111_rz" coef="1" />
      <joint joint="square_0_111_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_112" stiffness="38470.0" springlength="0">
      <site site="square_0_112_v1" />
      <site site="square_1_112_v3" />
    </spatial>
    <fixed name="torsion_v_0_112" stiffness="0.0854" springlength="0">
      <joint joint="square_1_112_rz" coef="1" />
      <joint joint="square_0_112_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_113" stiffness="38470.0" springlength="0">
      <site site="square_0_113_v1" />
      <site site="square_1_113_v3" />
    </spatial>
    <fixed name="torsion_v_0_113" stiffness="0.0854" springlength="0">
      <joint joint="square_1_113_rz" coef="1" />
      <joint joint="square_0_113_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_114" stiffness="38470.0" springlength="0">
      <site site="square_0_114_v1" />
      <site site="square_1_114_v3" />
    </spatial>
    <fixed name="torsion_v_0_114" stiffness="0.0854" springlength="0">
      <joint joint="square_1_114_rz" coef="1" />
      <joint joint="square_0_114_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_115" stiffness="38470.0" springlength="0">
      <site site="square_0_115_v1" />
      <site site="square_1_115_v3" />
    </spatial>
    <fixed name="torsion_v_0_115" stiffness="0.0854" springlength="0">
      <joint joint="square_1_115_rz" coef="1" />
      <joint joint="square_0_115_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_116" stiffness="38470.0" springlength="0">
      <site site="square_0_116_v1" />
      <site site="square_1_116_v3" />
    </spatial>
    <fixed name="torsion_v_0_116" stiffness="0.0854" springlength="0">
      <joint joint="square_1_116_rz" coef="1" />
      <joint joint="square_0_116_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_117" stiffness="38470.0" springlength="0">
      <site site="square_0_117_v1" />
      <site site="square_1_117_v3" />
    </spatial>
    <fixed name="torsion_v_0_117" stiffness="0.0854" springlength="0">
      <joint joint="square_1_117_rz" coef="1" />
      <joint joint="square_0_117_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_118" stiffness="38470.0" springlength="0">
      <site site="square_0_118_v1" />
      <site site="square_1_118_v3" />
    </spatial>
    <fixed name="torsion_v_0_118" stiffness="0.0854" springlength="0">
      <joint joint="square_1_118_rz" coef="1" />
      <joint joint="square_0_118_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_119" stiffness="38470.0" springlength="0">
      <site site="square_0_119_v1" />
      <site site="square_1_119_v3" />
    </spatial>
    <fixed name="torsion_v_0_119" stiffness="0.0854" springlength="0">
      <joint joint="square_1_119_rz" coef="1" />
      <joint joint="square_0_119_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_120" stiffness="38470.0" springlength="0">
      <site site="square_0_120_v1" />
      <site site="square_1_120_v3" />
    </spatial>
    <fixed name="torsion_v_0_120" stiffness="0.0854" springlength="0">
      <joint joint="square_1_120_rz" coef="1" />
      <joint joint="square_0_120_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_121" stiffness="38470.0" springlength="0">
      <site site="square_0_121_v1" />
      <site site="square_1_121_v3" />
    </spatial>
    <fixed name="torsion_v_0_121" stiffness="0.0854" springlength="0">
      <joint joint="square_1_121_rz" coef="1" />
      <joint joint="square_0_121_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_122" stiffness="38470.0" springlength="0">
      <site site="square_0_122_v1" />
      <site site="square_1_122_v3" />
    </spatial>
    <fixed name="torsion_v_0_122" stiffness="0.0854" springlength="0">
      <joint joint="square_1_122_rz" coef="1" />
      <joint joint="square_0_122_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_123" stiffness="38470.0" springlength="0">
      <site site="square_0_123_v1" />
      <site site="square_1_123_v3" />
    </spatial>
    <fixed name="torsion_v_0_123" stiffness="0.0854" springlength="0">
      <joint joint="square_1_123_rz" coef="1" />
      <joint joint="square_0_123_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_124" stiffness="38470.0" springlength="0">
      <site site="square_0_124_v1" />
      <site site="square_1_124_v3" />
    </spatial>
    <fixed name="torsion_v_0_124" stiffness="0.0854" springlength="0">
      <joint joint="square_1_124_rz" coef="1" />
      <joint joint="square_0_124_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_125" stiffness="38470.0" springlength="0">
      <site site="square_0_125_v1" />
      <site site="square_1_125_v3" />
    </spatial>
    <fixed name="torsion_v_0_125" stiffness="0.0854" springlength="0">
      <joint joint="square_1_125_rz" coef="1" />
      <joint joint="square_0_125_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_126" stiffness="38470.0" springlength="0">
      <site site="square_0_126_v1" />
      <site site="square_1_126_v3" />
    </spatial>
    <fixed name="torsion_v_0_126" stiffness="0.0854" springlength="0">
      <joint joint="square_1_126_rz" coef="1" />
      <joint joint="square_0_126_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_127" stiffness="38470.0" springlength="0">
      <site site="square_0_127_v1" />
      <site site="square_1_127_v3" />
    </spatial>
    <fixed name="torsion_v_0_127" stiffness="0.0854" springlength="0">
      <joint joint="square_1_127_rz" coef="1" />
      <joint joint="square_0_127_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_128" stiffness="38470.0" springlength="0">
      <site site="square_0_128_v1" />
      <site site="square_1_128_v3" />
    </spatial>
    <fixed name="torsion_v_0_128" stiffness="0.0854" springlength="0">
      <joint joint="square_1_128_rz" coef="1" />
      <joint joint="square_0_128_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_129" stiffness="38470.0" springlength="0">
      <site site="square_0_129_v1" />
      <site site="square_1_129_v3" />
    </spatial>
    <fixed name="torsion_v_0_129" stiffness="0.0854" springlength="0">
      <joint joint="square_1_129_rz" coef="1" />
      <joint joint="square_0_129_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_130" stiffness="38470.0" springlength="0">
      <site site="square_0_130_v1" />
      <site site="square_1_130_v3" />
    </spatial>
    <fixed name="torsion_v_0_130" stiffness="0.0854" springlength="0">
      <joint joint="square_1_130_rz" coef="1" />
      <joint joint="square_0_130_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_131" stiffness="38470.0" springlength="0">
      <site site="square_0_131_v1" />
      <site site="square_1_131_v3" />
    </spatial>
    <fixed name="torsion_v_0_131" stiffness="0.0854" springlength="0">
      <joint joint="square_1_131_rz" coef="1" />
      <joint joint="square_0_131_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_132" stiffness="38470.0" springlength="0">
      <site site="square_0_132_v1" />
      <site site="square_1_132_v3" />
    </spatial>
    <fixed name="torsion_v_0_132" stiffness="0.0854" springlength="0">
      <joint joint="square_1_132_rz" coef="1" />
      <joint joint="square_0_132_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_133" stiffness="38470.0" springlength="0">
      <site site="square_0_133_v1" />
      <site site="square_1_133_v3" />
    </spatial>
    <fixed name="torsion_v_0_133" stiffness="0.0854" springlength="0">
      <joint joint="square_1_133_rz" coef="1" />
      <joint joint="square_0_133_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_134" stiffness="38470.0" springlength="0">
      <site site="square_0_134_v1" />
      <site site="square_1_134_v3" />
    </spatial>
    <fixed name="torsion_v_0_134" stiffness="0.0854" springlength="0">
      <joint joint="square_1_134_rz" coef="1" />
      <joint joint="square_0_134_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_135" stiffness="38470.0" springlength="0">
      <site site="square_0_135_v1" />
      <site site="square_1_135_v3" />
    </spatial>
    <fixed name="torsion_v_0_135" stiffness="0.0854" springlength="0">
      <joint joint="square_1_135_rz" coef="1" />
      <joint joint="square_0_135_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_136" stiffness="38470.0" springlength="0">
      <site site="square_0_136_v1" />
      <site site="square_1_136_v3" />
    </spatial>
    <fixed name="torsion_v_0_136" stiffness="0.0854" springlength="0">
      <joint joint="square_1_136_rz" coef="1" />
      <joint joint="square_0_136_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_137" stiffness="38470.0" springlength="0">
      <site site="square_0_137_v1" />
      <site site="square_1_137_v3" />
    </spatial>
    <fixed name="torsion_v_0_137" stiffness="0.0854" springlength="0">
      <joint joint="square_1_137_rz" coef="1" />
      <joint joint="square_0_137_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_138" stiffness="38470.0" springlength="0">
      <site site="square_0_138_v1" />
      <site site="square_1_138_v3" />
    </spatial>
    <fixed name="torsion_v_0_138" stiffness="0.0854" springlength="0">
      <joint joint="square_1_138_rz" coef="1" />
      <joint joint="square_0_138_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_139" stiffness="38470.0" springlength="0">
      <site site="square_0_139_v1" />
      <site site="square_1_139_v3" />
    </spatial>
    <fixed name="torsion_v_0_139" stiffness="0.0854" springlength="0">
      <joint joint="square_1_139_rz" coef="1" />
      <joint joint="square_0_139_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_140" stiffness="38470.0" springlength="0">
      <site site="square_0_140_v1" />
      <site site="square_1_140_v3" />
    </spatial>
    <fixed name="torsion_v_0_140" stiffness="0.0854" springlength="0">
      <joint joint="square_1_140_rz" coef="1" />
      <joint joint="square_0_140_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_141" stiffness="38470.0" springlength="0">
      <site site="square_0_141_v1" />
      <site site="square_1_141_v3" />
    </spatial>
    <fixed name="torsion_v_0_141" stiffness="0.0854" springlength="0">
      <joint joint="square_1_141_rz" coef="1" />
      <joint joint="square_0_141_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_142" stiffness="38470.0" springlength="0">
      <site site="square_0_142_v1" />
      <site site="square_1_142_v3" />
    </spatial>
    <fixed name="torsion_v_0_142" stiffness="0.0854" springlength="0">
      <joint joint="square_1_142_rz" coef="1" />
      <joint joint="square_0_142_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_143" stiffness="38470.0" springlength="0">
      <site site="square_0_143_v1" />
      <site site="square_1_143_v3" />
    </spatial>
    <fixed name="torsion_v_0_143" stiffness="0.0854" springlength="0">
      <joint joint="square_1_143_rz" coef="1" />
      <joint joint="square_0_143_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_144" stiffness="38470.0" springlength="0">
      <site site="square_0_144_v1" />
      <site site="square_1_144_v3" />
    </spatial>
    <fixed name="torsion_v_0_144" stiffness="0.0854" springlength="0">
      <joint joint="square_1_144_rz" coef="1" />
      <joint joint="square_0_144_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_145" stiffness="38470.0" springlength="0">
      <site site="square_0_145_v1" />
      <site site="square_1_145_v3" />
    </spatial>
    <fixed name="torsion_v_0_145" stiffness="0.0854" springlength="0">
      <joint joint="square_1_145_rz" coef="1" />
      <joint joint="square_0_145_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_146" stiffness="38470.0" springlength="0">
      <site site="square_0_146_v1" />
      <site site="square_1_146_v3" />
    </spatial>
    <fixed name="torsion_v_0_146" stiffness="0.0854" springlength="0">
      <joint joint="square_1_146_rz" coef="1" />
      <joint joint="square_0_146_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_147" stiffness="38470.0" springlength="0">
      <site site="square_0_147_v1" />
      <site site="square_1_147_v3" />
    </spatial>
    <fixed name="torsion_v_0_147" stiffness="0.0854" springlength="0">
      <joint joint="square_1_147_rz" coef="1" />
      <joint joint="square_0_147_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_148" stiffness="38470.0" springlength="0">
      <site site="square_0_148_v1" />
      <site site="square_1_148_v3" />
    </spatial>
    <fixed name="torsion_v_0_148" stiffness="0.0854" springlength="0">
      <joint joint="square_1_148_rz" coef="1" />
      <joint joint="square_0_148_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_149" stiffness="38470.0" springlength="0">
      <site site="square_0_149_v1" />
      <site site="square_1_149_v3" />
    </spatial>
    <fixed name="torsion_v_0_149" stiffness="0.0854" springlength="0">
      <joint joint="square_1_149_rz" coef="1" />
      <joint joint="square_0_149_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_150" stiffness="38470.0" springlength="0">
      <site site="square_0_150_v1" />
      <site site="square_1_150_v3" />
    </spatial>
    <fixed name="torsion_v_0_150" stiffness="0.0854" springlength="0">
      <joint joint="square_1_150_rz" coef="1" />
      <joint joint="square_0_150_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_151" stiffness="38470.0" springlength="0">
      <site site="square_0_151_v1" />
      <site site="square_1_151_v3" />
    </spatial>
    <fixed name="torsion_v_0_151" stiffness="0.0854" springlength="0">
      <joint joint="square_1_151_rz" coef="1" />
      <joint joint="square_0_151_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_152" stiffness="38470.0" springlength="0">
      <site site="square_0_152_v1" />
      <site site="square_1_152_v3" />
    </spatial>
    <fixed name="torsion_v_0_152" stiffness="0.0854" springlength="0">
      <joint joint="square_1_152_rz" coef="1" />
      <joint joint="square_0_152_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_153" stiffness="38470.0" springlength="0">
      <site site="square_0_153_v1" />
      <site site="square_1_153_v3" />
    </spatial>
    <fixed name="torsion_v_0_153" stiffness="0.0854" springlength="0">
      <joint joint="square_1_153_rz" coef="1" />
      <joint joint="square_0_153_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_154" stiffness="38470.0" springlength="0">
      <site site="square_0_154_v1" />
      <site site="square_1_154_v3" />
    </spatial>
    <fixed name="torsion_v_0_154" stiffness="0.0854" springlength="0">
      <joint joint="square_1_154_rz" coef="1" />
      <joint joint="square_0_154_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_155" stiffness="38470.0" springlength="0">
      <site site="square_0_155_v1" />
      <site site="square_1_155_v3" />
    </spatial>
    <fixed name="torsion_v_0_155" stiffness="0.0854" springlength="0">
      <joint joint="square_1_155_rz" coef="1" />
      <joint joint="square_0_155_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_156" stiffness="38470.0" springlength="0">
      <site site="square_0_156_v1" />
      <site site="square_1_156_v3" />
    </spatial>
    <fixed name="torsion_v_0_156" stiffness="0.0854" springlength="0">
      <joint joint="square_1_156_rz" coef="1" />
      <joint joint="square_0_156_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_157" stiffness="38470.0" springlength="0">
      <site site="square_0_157_v1" />
      <site site="square_1_157_v3" />
    </spatial>
    <fixed name="torsion_v_0_157" stiffness="0.0854" springlength="0">
      <joint joint="square_1_157_rz" coef="1" />
      <joint joint="square_0_157_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_158" stiffness="38470.0" springlength="0">
      <site site="square_0_158_v1" />
      <site site="square_1_158_v3" />
    </spatial>
    <fixed name="torsion_v_0_158" stiffness="0.0854" springlength="0">
      <joint joint="square_1_158_rz" coef="1" />
      <joint joint="square_0_158_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_159" stiffness="38470.0" springlength="0">
      <site site="square_0_159_v1" />
      <site site="square_1_159_v3" />
    </spatial>
    <fixed name="torsion_v_0_159" stiffness="0.0854" springlength="0">
      <joint joint="square_1_159_rz" coef="1" />
      <joint joint="square_0_159_rz" coef="-1" />
    </fixed>
  </tendon>
</mujoco>
