<mujoco model="quasistatic_mirror">
  <compiler angle="radian" />
  <option timestep="0.0001" gravity="0 0 0" integrator="RK4">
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
      <joint name="square_0_1_y" type="slide" axis="0 1 0" />
      <joint name="square_0_1_rz" />
      <site name="square_0_1_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_1_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_1_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_1_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_2" pos="0.02000040024432479 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_2_x" type="slide" axis="1 0 0" />
      <joint name="square_0_2_y" type="slide" axis="0 1 0" />
      <joint name="square_0_2_rz" />
      <site name="square_0_2_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_2_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_2_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_2_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_3" pos="0.030000600366487187 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_3_x" type="slide" axis="1 0 0" />
      <joint name="square_0_3_y" type="slide" axis="0 1 0" />
      <joint name="square_0_3_rz" />
      <site name="square_0_3_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_3_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_3_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_3_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_4" pos="0.04000080048864958 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_4_x" type="slide" axis="1 0 0" />
      <joint name="square_0_4_y" type="slide" axis="0 1 0" />
      <joint name="square_0_4_rz" />
      <site name="square_0_4_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_4_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_4_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_4_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_5" pos="0.050001000610811974 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_5_x" type="slide" axis="1 0 0" />
      <joint name="square_0_5_y" type="slide" axis="0 1 0" />
      <joint name="square_0_5_rz" />
      <site name="square_0_5_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_5_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_5_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_5_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_6" pos="0.06000120073297437 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_6_x" type="slide" axis="1 0 0" />
      <joint name="square_0_6_y" type="slide" axis="0 1 0" />
      <joint name="square_0_6_rz" />
      <site name="square_0_6_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_6_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_6_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_6_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_7" pos="0.07000140085513677 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_7_x" type="slide" axis="1 0 0" />
      <joint name="square_0_7_y" type="slide" axis="0 1 0" />
      <joint name="square_0_7_rz" />
      <site name="square_0_7_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_7_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_7_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_7_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_8" pos="0.08000160097729916 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_8_x" type="slide" axis="1 0 0" />
      <joint name="square_0_8_y" type="slide" axis="0 1 0" />
      <joint name="square_0_8_rz" />
      <site name="square_0_8_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_8_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_8_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_8_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_9" pos="0.09000180109946156 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_9_x" type="slide" axis="1 0 0" />
      <joint name="square_0_9_y" type="slide" axis="0 1 0" />
      <joint name="square_0_9_rz" />
      <site name="square_0_9_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_9_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_9_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_9_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_10" pos="0.10000200122162395 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_10_x" type="slide" axis="1 0 0" />
      <joint name="square_0_10_y" type="slide" axis="0 1 0" />
      <joint name="square_0_10_rz" />
      <site name="square_0_10_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_10_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_10_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_10_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_11" pos="0.11000220134378635 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_11_x" type="slide" axis="1 0 0" />
      <joint name="square_0_11_y" type="slide" axis="0 1 0" />
      <joint name="square_0_11_rz" />
      <site name="square_0_11_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_11_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_11_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_11_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_12" pos="0.12000240146594875 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_12_x" type="slide" axis="1 0 0" />
      <joint name="square_0_12_y" type="slide" axis="0 1 0" />
      <joint name="square_0_12_rz" />
      <site name="square_0_12_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_12_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_12_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_12_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_13" pos="0.13000260158811114 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_13_x" type="slide" axis="1 0 0" />
      <joint name="square_0_13_y" type="slide" axis="0 1 0" />
      <joint name="square_0_13_rz" />
      <site name="square_0_13_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_13_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_13_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_13_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_14" pos="0.14000280171027354 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_14_x" type="slide" axis="1 0 0" />
      <joint name="square_0_14_y" type="slide" axis="0 1 0" />
      <joint name="square_0_14_rz" />
      <site name="square_0_14_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_14_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_14_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_14_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_15" pos="0.15000300183243592 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_15_x" type="slide" axis="1 0 0" />
      <joint name="square_0_15_y" type="slide" axis="0 1 0" />
      <joint name="square_0_15_rz" />
      <site name="square_0_15_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_15_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_15_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_15_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_16" pos="0.16000320195459833 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_16_x" type="slide" axis="1 0 0" />
      <joint name="square_0_16_y" type="slide" axis="0 1 0" />
      <joint name="square_0_16_rz" />
      <site name="square_0_16_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_16_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_16_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_16_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_17" pos="0.17000340207676073 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_17_x" type="slide" axis="1 0 0" />
      <joint name="square_0_17_y" type="slide" axis="0 1 0" />
      <joint name="square_0_17_rz" />
      <site name="square_0_17_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_17_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_17_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_17_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_18" pos="0.1800036021989231 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_18_x" type="slide" axis="1 0 0" />
      <joint name="square_0_18_y" type="slide" axis="0 1 0" />
      <joint name="square_0_18_rz" />
      <site name="square_0_18_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_18_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_18_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_18_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_19" pos="0.19000380232108552 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <site name="square_0_19_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_19_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_19_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_19_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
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
      <joint name="square_1_1_y" type="slide" axis="0 1 0" />
      <joint name="square_1_1_rz" />
      <site name="square_1_1_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_1_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_1_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_1_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_2" pos="0.02000040024432479 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_2_x" type="slide" axis="1 0 0" />
      <joint name="square_1_2_y" type="slide" axis="0 1 0" />
      <joint name="square_1_2_rz" />
      <site name="square_1_2_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_2_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_2_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_2_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_3" pos="0.030000600366487187 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_3_x" type="slide" axis="1 0 0" />
      <joint name="square_1_3_y" type="slide" axis="0 1 0" />
      <joint name="square_1_3_rz" />
      <site name="square_1_3_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_3_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_3_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_3_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_4" pos="0.04000080048864958 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_4_x" type="slide" axis="1 0 0" />
      <joint name="square_1_4_y" type="slide" axis="0 1 0" />
      <joint name="square_1_4_rz" />
      <site name="square_1_4_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_4_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_4_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_4_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_5" pos="0.050001000610811974 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_5_x" type="slide" axis="1 0 0" />
      <joint name="square_1_5_y" type="slide" axis="0 1 0" />
      <joint name="square_1_5_rz" />
      <site name="square_1_5_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_5_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_5_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_5_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_6" pos="0.06000120073297437 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_6_x" type="slide" axis="1 0 0" />
      <joint name="square_1_6_y" type="slide" axis="0 1 0" />
      <joint name="square_1_6_rz" />
      <site name="square_1_6_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_6_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_6_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_6_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_7" pos="0.07000140085513677 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_7_x" type="slide" axis="1 0 0" />
      <joint name="square_1_7_y" type="slide" axis="0 1 0" />
      <joint name="square_1_7_rz" />
      <site name="square_1_7_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_7_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_7_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_7_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_8" pos="0.08000160097729916 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_8_x" type="slide" axis="1 0 0" />
      <joint name="square_1_8_y" type="slide" axis="0 1 0" />
      <joint name="square_1_8_rz" />
      <site name="square_1_8_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_8_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_8_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_8_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_9" pos="0.09000180109946156 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_9_x" type="slide" axis="1 0 0" />
      <joint name="square_1_9_y" type="slide" axis="0 1 0" />
      <joint name="square_1_9_rz" />
      <site name="square_1_9_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_9_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_9_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_9_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_10" pos="0.10000200122162395 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_10_x" type="slide" axis="1 0 0" />
      <joint name="square_1_10_y" type="slide" axis="0 1 0" />
      <joint name="square_1_10_rz" />
      <site name="square_1_10_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_10_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_10_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_10_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_11" pos="0.11000220134378635 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_11_x" type="slide" axis="1 0 0" />
      <joint name="square_1_11_y" type="slide" axis="0 1 0" />
      <joint name="square_1_11_rz" />
      <site name="square_1_11_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_11_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_11_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_11_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_12" pos="0.12000240146594875 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_12_x" type="slide" axis="1 0 0" />
      <joint name="square_1_12_y" type="slide" axis="0 1 0" />
      <joint name="square_1_12_rz" />
      <site name="square_1_12_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_12_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_12_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_12_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_13" pos="0.13000260158811114 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_13_x" type="slide" axis="1 0 0" />
      <joint name="square_1_13_y" type="slide" axis="0 1 0" />
      <joint name="square_1_13_rz" />
      <site name="square_1_13_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_13_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_13_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_13_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_14" pos="0.14000280171027354 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_14_x" type="slide" axis="1 0 0" />
      <joint name="square_1_14_y" type="slide" axis="0 1 0" />
      <joint name="square_1_14_rz" />
      <site name="square_1_14_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_14_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_14_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_14_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_15" pos="0.15000300183243592 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_15_x" type="slide" axis="1 0 0" />
      <joint name="square_1_15_y" type="slide" axis="0 1 0" />
      <joint name="square_1_15_rz" />
      <site name="square_1_15_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_15_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_15_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_15_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_16" pos="0.16000320195459833 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_16_x" type="slide" axis="1 0 0" />
      <joint name="square_1_16_y" type="slide" axis="0 1 0" />
      <joint name="square_1_16_rz" />
      <site name="square_1_16_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_16_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_16_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_16_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_17" pos="0.17000340207676073 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_17_x" type="slide" axis="1 0 0" />
      <joint name="square_1_17_y" type="slide" axis="0 1 0" />
      <joint name="square_1_17_rz" />
      <site name="square_1_17_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_17_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_17_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_17_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_18" pos="0.1800036021989231 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_18_x" type="slide" axis="1 0 0" />
      <joint name="square_1_18_y" type="slide" axis="0 1 0" />
      <joint name="square_1_18_rz" />
      <site name="square_1_18_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_18_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_18_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_18_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_19" pos="0.19000380232108552 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <site name="square_1_19_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_19_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_19_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_19_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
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
      <joint joint="square_0_18_rz" coef="-1" />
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
      <joint joint="square_1_18_rz" coef="-1" />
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
  </tendon>
</mujoco>
