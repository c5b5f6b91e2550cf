<mujoco model="collision_6x40">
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
      <joint name="square_0_19_x" type="slide" axis="1 0 0" />
      <joint name="square_0_19_y" type="slide" axis="0 1 0" />
      <joint name="square_0_19_rz" />
      <site name="square_0_19_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_19_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_19_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_19_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_20" pos="0.2000040024432479 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_20_x" type="slide" axis="1 0 0" />
      <joint name="square_0_20_y" type="slide" axis="0 1 0" />
      <joint name="square_0_20_rz" />
      <site name="square_0_20_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_20_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_20_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_20_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_21" pos="0.2100042025654103 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_21_x" type="slide" axis="1 0 0" />
      <joint name="square_0_21_y" type="slide" axis="0 1 0" />
      <joint name="square_0_21_rz" />
      <site name="square_0_21_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_21_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_21_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_21_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_22" pos="0.2200044026875727 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_22_x" type="slide" axis="1 0 0" />
      <joint name="square_0_22_y" type="slide" axis="0 1 0" />
      <joint name="square_0_22_rz" />
      <site name="square_0_22_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_22_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_22_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_22_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_23" pos="0.2300046028097351 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_23_x" type="slide" axis="1 0 0" />
      <joint name="square_0_23_y" type="slide" axis="0 1 0" />
      <joint name="square_0_23_rz" />
      <site name="square_0_23_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_23_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_23_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_23_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_24" pos="0.2400048029318975 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_24_x" type="slide" axis="1 0 0" />
      <joint name="square_0_24_y" type="slide" axis="0 1 0" />
      <joint name="square_0_24_rz" />
      <site name="square_0_24_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_24_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_24_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_24_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_25" pos="0.25000500305405987 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_25_x" type="slide" axis="1 0 0" />
      <joint name="square_0_25_y" type="slide" axis="0 1 0" />
      <joint name="square_0_25_rz" />
      <site name="square_0_25_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_25_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_25_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_25_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_26" pos="0.2600052031762223 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_26_x" type="slide" axis="1 0 0" />
      <joint name="square_0_26_y" type="slide" axis="0 1 0" />
      <joint name="square_0_26_rz" />
      <site name="square_0_26_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_26_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_26_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_26_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_27" pos="0.2700054032983847 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_27_x" type="slide" axis="1 0 0" />
      <joint name="square_0_27_y" type="slide" axis="0 1 0" />
      <joint name="square_0_27_rz" />
      <site name="square_0_27_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_27_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_27_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_27_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_28" pos="0.2800056034205471 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_28_x" type="slide" axis="1 0 0" />
      <joint name="square_0_28_y" type="slide" axis="0 1 0" />
      <joint name="square_0_28_rz" />
      <site name="square_0_28_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_28_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_28_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_28_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_29" pos="0.2900058035427095 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_29_x" type="slide" axis="1 0 0" />
      <joint name="square_0_29_y" type="slide" axis="0 1 0" />
      <joint name="square_0_29_rz" />
      <site name="square_0_29_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_29_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_29_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_29_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_30" pos="0.30000600366487185 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_30_x" type="slide" axis="1 0 0" />
      <joint name="square_0_30_y" type="slide" axis="0 1 0" />
      <joint name="square_0_30_rz" />
      <site name="square_0_30_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_30_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_30_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_30_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_31" pos="0.31000620378703425 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_31_x" type="slide" axis="1 0 0" />
      <joint name="square_0_31_y" type="slide" axis="0 1 0" />
      <joint name="square_0_31_rz" />
      <site name="square_0_31_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_31_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_31_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_31_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_32" pos="0.32000640390919666 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_32_x" type="slide" axis="1 0 0" />
      <joint name="square_0_32_y" type="slide" axis="0 1 0" />
      <joint name="square_0_32_rz" />
      <site name="square_0_32_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_32_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_32_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_32_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_33" pos="0.33000660403135906 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_33_x" type="slide" axis="1 0 0" />
      <joint name="square_0_33_y" type="slide" axis="0 1 0" />
      <joint name="square_0_33_rz" />
      <site name="square_0_33_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_33_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_33_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_33_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_34" pos="0.34000680415352147 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_34_x" type="slide" axis="1 0 0" />
      <joint name="square_0_34_y" type="slide" axis="0 1 0" />
      <joint name="square_0_34_rz" />
      <site name="square_0_34_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_34_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_34_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_34_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_35" pos="0.3500070042756838 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_35_x" type="slide" axis="1 0 0" />
      <joint name="square_0_35_y" type="slide" axis="0 1 0" />
      <joint name="square_0_35_rz" />
      <site name="square_0_35_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_35_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_35_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_35_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_36" pos="0.3600072043978462 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_36_x" type="slide" axis="1 0 0" />
      <joint name="square_0_36_y" type="slide" axis="0 1 0" />
      <joint name="square_0_36_rz" />
      <site name="square_0_36_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_36_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_36_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_36_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_37" pos="0.37000740452000863 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_37_x" type="slide" axis="1 0 0" />
      <joint name="square_0_37_y" type="slide" axis="0 1 0" />
      <joint name="square_0_37_rz" />
      <site name="square_0_37_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_0_37_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_0_37_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_37_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_0_38" pos="0.38000760464217104 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_38_x" type="slide" axis="1 0 0" />
      <joint name="square_0_38_y" type="slide" axis="0 1 0" />
      <joint name="square_0_38_rz" />
      <site name="square_0_38_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_0_38_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_0_38_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_0_38_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_0_39" pos="0.39000780476433344 0.0 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_0_39_x" type="slide" axis="1 0 0" />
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
      <joint name="square_1_19_x" type="slide" axis="1 0 0" />
      <joint name="square_1_19_y" type="slide" axis="0 1 0" />
      <joint name="square_1_19_rz" />
      <site name="square_1_19_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_19_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_19_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_19_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_20" pos="0.2000040024432479 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_20_x" type="slide" axis="1 0 0" />
      <joint name="square_1_20_y" type="slide" axis="0 1 0" />
      <joint name="square_1_20_rz" />
      <site name="square_1_20_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_20_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_20_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_20_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_21" pos="0.2100042025654103 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_21_x" type="slide" axis="1 0 0" />
      <joint name="square_1_21_y" type="slide" axis="0 1 0" />
      <joint name="square_1_21_rz" />
      <site name="square_1_21_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_21_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_21_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_21_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_22" pos="0.2200044026875727 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_22_x" type="slide" axis="1 0 0" />
      <joint name="square_1_22_y" type="slide" axis="0 1 0" />
      <joint name="square_1_22_rz" />
      <site name="square_1_22_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_22_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_22_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_22_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_23" pos="0.2300046028097351 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_23_x" type="slide" axis="1 0 0" />
      <joint name="square_1_23_y" type="slide" axis="0 1 0" />
      <joint name="square_1_23_rz" />
      <site name="square_1_23_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_23_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_23_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_23_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_24" pos="0.2400048029318975 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_24_x" type="slide" axis="1 0 0" />
      <joint name="square_1_24_y" type="slide" axis="0 1 0" />
      <joint name="square_1_24_rz" />
      <site name="square_1_24_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_24_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_24_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_24_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_25" pos="0.25000500305405987 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_25_x" type="slide" axis="1 0 0" />
      <joint name="square_1_25_y" type="slide" axis="0 1 0" />
      <joint name="square_1_25_rz" />
      <site name="square_1_25_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_25_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_25_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_25_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_26" pos="0.2600052031762223 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_26_x" type="slide" axis="1 0 0" />
      <joint name="square_1_26_y" type="slide" axis="0 1 0" />
      <joint name="square_1_26_rz" />
      <site name="square_1_26_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_26_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_26_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_26_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_27" pos="0.2700054032983847 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_27_x" type="slide" axis="1 0 0" />
      <joint name="square_1_27_y" type="slide" axis="0 1 0" />
      <joint name="square_1_27_rz" />
      <site name="square_1_27_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_27_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_27_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_27_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_28" pos="0.2800056034205471 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_28_x" type="slide" axis="1 0 0" />
      <joint name="square_1_28_y" type="slide" axis="0 1 0" />
      <joint name="square_1_28_rz" />
      <site name="square_1_28_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_28_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_28_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_28_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_29" pos="0.2900058035427095 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_29_x" type="slide" axis="1 0 0" />
      <joint name="square_1_29_y" type="slide" axis="0 1 0" />
      <joint name="square_1_29_rz" />
      <site name="square_1_29_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_29_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_29_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_29_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_30" pos="0.30000600366487185 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_30_x" type="slide" axis="1 0 0" />
      <joint name="square_1_30_y" type="slide" axis="0 1 0" />
      <joint name="square_1_30_rz" />
      <site name="square_1_30_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_30_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_30_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_30_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_31" pos="0.31000620378703425 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_31_x" type="slide" axis="1 0 0" />
      <joint name="square_1_31_y" type="slide" axis="0 1 0" />
      <joint name="square_1_31_rz" />
      <site name="square_1_31_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_31_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_31_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_31_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_32" pos="0.32000640390919666 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_32_x" type="slide" axis="1 0 0" />
      <joint name="square_1_32_y" type="slide" axis="0 1 0" />
      <joint name="square_1_32_rz" />
      <site name="square_1_32_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_32_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_32_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_32_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_33" pos="0.33000660403135906 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_33_x" type="slide" axis="1 0 0" />
      <joint name="square_1_33_y" type="slide" axis="0 1 0" />
      <joint name="square_1_33_rz" />
      <site name="square_1_33_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_33_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_33_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_33_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_34" pos="0.34000680415352147 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_34_x" type="slide" axis="1 0 0" />
      <joint name="square_1_34_y" type="slide" axis="0 1 0" />
      <joint name="square_1_34_rz" />
      <site name="square_1_34_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_34_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_34_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_34_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_35" pos="0.3500070042756838 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_35_x" type="slide" axis="1 0 0" />
      <joint name="square_1_35_y" type="slide" axis="0 1 0" />
      <joint name="square_1_35_rz" />
      <site name="square_1_35_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_35_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_35_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_35_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_36" pos="0.3600072043978462 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_36_x" type="slide" axis="1 0 0" />
      <joint name="square_1_36_y" type="slide" axis="0 1 0" />
      <joint name="square_1_36_rz" />
      <site name="square_1_36_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_36_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_36_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_36_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_37" pos="0.37000740452000863 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_37_x" type="slide" axis="1 0 0" />
      <joint name="square_1_37_y" type="slide" axis="0 1 0" />
      <joint name="square_1_37_rz" />
      <site name="square_1_37_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_37_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_37_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_37_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_1_38" pos="0.38000760464217104 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_38_x" type="slide" axis="1 0 0" />
      <joint name="square_1_38_y" type="slide" axis="0 1 0" />
      <joint name="square_1_38_rz" />
      <site name="square_1_38_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_1_38_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_1_38_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_38_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_1_39" pos="0.39000780476433344 0.010000200122162396 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_1_39_x" type="slide" axis="1 0 0" />
      <site name="square_1_39_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_1_39_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_1_39_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_1_39_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_0" pos="0.0 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_0_x" type="slide" axis="1 0 0" />
      <site name="square_2_0_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_0_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_0_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_0_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_1" pos="0.010000200122162396 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_1_x" type="slide" axis="1 0 0" />
      <joint name="square_2_1_y" type="slide" axis="0 1 0" />
      <joint name="square_2_1_rz" />
      <site name="square_2_1_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_1_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_1_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_1_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_2" pos="0.02000040024432479 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_2_x" type="slide" axis="1 0 0" />
      <joint name="square_2_2_y" type="slide" axis="0 1 0" />
      <joint name="square_2_2_rz" />
      <site name="square_2_2_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_2_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_2_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_2_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_3" pos="0.030000600366487187 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_3_x" type="slide" axis="1 0 0" />
      <joint name="square_2_3_y" type="slide" axis="0 1 0" />
      <joint name="square_2_3_rz" />
      <site name="square_2_3_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_3_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_3_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_3_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_4" pos="0.04000080048864958 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_4_x" type="slide" axis="1 0 0" />
      <joint name="square_2_4_y" type="slide" axis="0 1 0" />
      <joint name="square_2_4_rz" />
      <site name="square_2_4_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_4_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_4_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_4_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_5" pos="0.050001000610811974 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_5_x" type="slide" axis="1 0 0" />
      <joint name="square_2_5_y" type="slide" axis="0 1 0" />
      <joint name="square_2_5_rz" />
      <site name="square_2_5_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_5_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_5_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_5_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_6" pos="0.06000120073297437 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_6_x" type="slide" axis="1 0 0" />
      <joint name="square_2_6_y" type="slide" axis="0 1 0" />
      <joint name="square_2_6_rz" />
      <site name="square_2_6_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_6_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_6_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_6_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_7" pos="0.07000140085513677 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_7_x" type="slide" axis="1 0 0" />
      <joint name="square_2_7_y" type="slide" axis="0 1 0" />
      <joint name="square_2_7_rz" />
      <site name="square_2_7_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_7_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_7_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_7_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_8" pos="0.08000160097729916 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_8_x" type="slide" axis="1 0 0" />
      <joint name="square_2_8_y" type="slide" axis="0 1 0" />
      <joint name="square_2_8_rz" />
      <site name="square_2_8_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_8_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_8_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_8_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_9" pos="0.09000180109946156 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_9_x" type="slide" axis="1 0 0" />
      <joint name="square_2_9_y" type="slide" axis="0 1 0" />
      <joint name="square_2_9_rz" />
      <site name="square_2_9_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_9_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_9_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_9_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_10" pos="0.10000200122162395 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_10_x" type="slide" axis="1 0 0" />
      <joint name="square_2_10_y" type="slide" axis="0 1 0" />
      <joint name="square_2_10_rz" />
      <site name="square_2_10_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_10_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_10_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_10_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_11" pos="0.11000220134378635 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_11_x" type="slide" axis="1 0 0" />
      <joint name="square_2_11_y" type="slide" axis="0 1 0" />
      <joint name="square_2_11_rz" />
      <site name="square_2_11_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_11_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_11_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_11_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_12" pos="0.12000240146594875 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_12_x" type="slide" axis="1 0 0" />
      <joint name="square_2_12_y" type="slide" axis="0 1 0" />
      <joint name="square_2_12_rz" />
      <site name="square_2_12_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_12_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_12_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_12_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_13" pos="0.13000260158811114 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_13_x" type="slide" axis="1 0 0" />
      <joint name="square_2_13_y" type="slide" axis="0 1 0" />
      <joint name="square_2_13_rz" />
      <site name="square_2_13_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_13_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_13_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_13_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_14" pos="0.14000280171027354 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_14_x" type="slide" axis="1 0 0" />
      <joint name="square_2_14_y" type="slide" axis="0 1 0" />
      <joint name="square_2_14_rz" />
      <site name="square_2_14_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_14_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_14_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_14_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_15" pos="0.15000300183243592 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_15_x" type="slide" axis="1 0 0" />
      <joint name="square_2_15_y" type="slide" axis="0 1 0" />
      <joint name="square_2_15_rz" />
      <site name="square_2_15_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_15_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_15_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_15_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_16" pos="0.16000320195459833 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_16_x" type="slide" axis="1 0 0" />
      <joint name="square_2_16_y" type="slide" axis="0 1 0" />
      <joint name="square_2_16_rz" />
      <site name="square_2_16_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_16_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_16_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_16_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_17" pos="0.17000340207676073 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_17_x" type="slide" axis="1 0 0" />
      <joint name="square_2_17_y" type="slide" axis="0 1 0" />
      <joint name="square_2_17_rz" />
      <site name="square_2_17_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_17_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_17_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_17_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_18" pos="0.1800036021989231 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_18_x" type="slide" axis="1 0 0" />
      <joint name="square_2_18_y" type="slide" axis="0 1 0" />
      <joint name="square_2_18_rz" />
      <site name="square_2_18_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_18_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_18_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_18_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_19" pos="0.19000380232108552 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_19_x" type="slide" axis="1 0 0" />
      <joint name="square_2_19_y" type="slide" axis="0 1 0" />
      <joint name="square_2_19_rz" />
      <site name="square_2_19_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_19_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_19_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_19_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_20" pos="0.2000040024432479 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_20_x" type="slide" axis="1 0 0" />
      <joint name="square_2_20_y" type="slide" axis="0 1 0" />
      <joint name="square_2_20_rz" />
      <site name="square_2_20_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_20_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_20_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_20_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_21" pos="0.2100042025654103 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_21_x" type="slide" axis="1 0 0" />
      <joint name="square_2_21_y" type="slide" axis="0 1 0" />
      <joint name="square_2_21_rz" />
      <site name="square_2_21_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_21_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_21_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_21_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_22" pos="0.2200044026875727 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_22_x" type="slide" axis="1 0 0" />
      <joint name="square_2_22_y" type="slide" axis="0 1 0" />
      <joint name="square_2_22_rz" />
      <site name="square_2_22_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_22_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_22_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_22_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_23" pos="0.2300046028097351 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_23_x" type="slide" axis="1 0 0" />
      <joint name="square_2_23_y" type="slide" axis="0 1 0" />
      <joint name="square_2_23_rz" />
      <site name="square_2_23_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_23_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_23_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_23_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_24" pos="0.2400048029318975 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_24_x" type="slide" axis="1 0 0" />
      <joint name="square_2_24_y" type="slide" axis="0 1 0" />
      <joint name="square_2_24_rz" />
      <site name="square_2_24_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_24_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_24_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_24_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_25" pos="0.25000500305405987 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_25_x" type="slide" axis="1 0 0" />
      <joint name="square_2_25_y" type="slide" axis="0 1 0" />
      <joint name="square_2_25_rz" />
      <site name="square_2_25_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_25_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_25_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_25_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_26" pos="0.2600052031762223 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_26_x" type="slide" axis="1 0 0" />
      <joint name="square_2_26_y" type="slide" axis="0 1 0" />
      <joint name="square_2_26_rz" />
      <site name="square_2_26_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_26_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_26_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_26_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_27" pos="0.2700054032983847 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_27_x" type="slide" axis="1 0 0" />
      <joint name="square_2_27_y" type="slide" axis="0 1 0" />
      <joint name="square_2_27_rz" />
      <site name="square_2_27_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_27_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_27_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_27_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_28" pos="0.2800056034205471 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_28_x" type="slide" axis="1 0 0" />
      <joint name="square_2_28_y" type="slide" axis="0 1 0" />
      <joint name="square_2_28_rz" />
      <site name="square_2_28_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_28_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_28_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_28_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_29" pos="0.2900058035427095 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_29_x" type="slide" axis="1 0 0" />
      <joint name="square_2_29_y" type="slide" axis="0 1 0" />
      <joint name="square_2_29_rz" />
      <site name="square_2_29_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_29_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_29_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_29_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_30" pos="0.30000600366487185 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_30_x" type="slide" axis="1 0 0" />
      <joint name="square_2_30_y" type="slide" axis="0 1 0" />
      <joint name="square_2_30_rz" />
      <site name="square_2_30_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_30_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_30_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_30_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_31" pos="0.31000620378703425 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_31_x" type="slide" axis="1 0 0" />
      <joint name="square_2_31_y" type="slide" axis="0 1 0" />
      <joint name="square_2_31_rz" />
      <site name="square_2_31_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_31_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_31_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_31_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_32" pos="0.32000640390919666 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_32_x" type="slide" axis="1 0 0" />
      <joint name="square_2_32_y" type="slide" axis="0 1 0" />
      <joint name="square_2_32_rz" />
      <site name="square_2_32_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_32_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_32_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_32_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_33" pos="0.33000660403135906 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_33_x" type="slide" axis="1 0 0" />
      <joint name="square_2_33_y" type="slide" axis="0 1 0" />
      <joint name="square_2_33_rz" />
      <site name="square_2_33_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_33_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_33_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_33_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_34" pos="0.34000680415352147 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_34_x" type="slide" axis="1 0 0" />
      <joint name="square_2_34_y" type="slide" axis="0 1 0" />
      <joint name="square_2_34_rz" />
      <site name="square_2_34_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_34_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_34_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_34_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_35" pos="0.3500070042756838 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_35_x" type="slide" axis="1 0 0" />
      <joint name="square_2_35_y" type="slide" axis="0 1 0" />
      <joint name="square_2_35_rz" />
      <site name="square_2_35_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_35_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_35_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_35_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_36" pos="0.3600072043978462 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_36_x" type="slide" axis="1 0 0" />
      <joint name="square_2_36_y" type="slide" axis="0 1 0" />
      <joint name="square_2_36_rz" />
      <site name="square_2_36_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_36_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_36_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_36_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_37" pos="0.37000740452000863 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_37_x" type="slide" axis="1 0 0" />
      <joint name="square_2_37_y" type="slide" axis="0 1 0" />
      <joint name="square_2_37_rz" />
      <site name="square_2_37_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_37_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_37_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_37_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_2_38" pos="0.38000760464217104 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_38_x" type="slide" axis="1 0 0" />
      <joint name="square_2_38_y" type="slide" axis="0 1 0" />
      <joint name="square_2_38_rz" />
      <site name="square_2_38_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_38_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_2_38_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_2_38_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_2_39" pos="0.39000780476433344 0.02000040024432479 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_2_39_x" type="slide" axis="1 0 0" />
      <site name="square_2_39_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_2_39_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_2_39_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_2_39_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_0" pos="0.0 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_0_x" type="slide" axis="1 0 0" />
      <site name="square_3_0_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_0_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_0_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_0_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_1" pos="0.010000200122162396 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_1_x" type="slide" axis="1 0 0" />
      <joint name="square_3_1_y" type="slide" axis="0 1 0" />
      <joint name="square_3_1_rz" />
      <site name="square_3_1_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_1_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_1_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_1_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_2" pos="0.02000040024432479 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_2_x" type="slide" axis="1 0 0" />
      <joint name="square_3_2_y" type="slide" axis="0 1 0" />
      <joint name="square_3_2_rz" />
      <site name="square_3_2_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_2_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_2_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_2_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_3" pos="0.030000600366487187 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_3_x" type="slide" axis="1 0 0" />
      <joint name="square_3_3_y" type="slide" axis="0 1 0" />
      <joint name="square_3_3_rz" />
      <site name="square_3_3_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_3_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_3_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_3_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_4" pos="0.04000080048864958 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_4_x" type="slide" axis="1 0 0" />
      <joint name="square_3_4_y" type="slide" axis="0 1 0" />
      <joint name="square_3_4_rz" />
      <site name="square_3_4_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_4_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_4_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_4_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_5" pos="0.050001000610811974 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_5_x" type="slide" axis="1 0 0" />
      <joint name="square_3_5_y" type="slide" axis="0 1 0" />
      <joint name="square_3_5_rz" />
      <site name="square_3_5_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_5_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_5_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_5_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_6" pos="0.06000120073297437 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_6_x" type="slide" axis="1 0 0" />
      <joint name="square_3_6_y" type="slide" axis="0 1 0" />
      <joint name="square_3_6_rz" />
      <site name="square_3_6_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_6_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_6_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_6_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_7" pos="0.07000140085513677 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_7_x" type="slide" axis="1 0 0" />
      <joint name="square_3_7_y" type="slide" axis="0 1 0" />
      <joint name="square_3_7_rz" />
      <site name="square_3_7_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_7_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_7_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_7_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_8" pos="0.08000160097729916 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_8_x" type="slide" axis="1 0 0" />
      <joint name="square_3_8_y" type="slide" axis="0 1 0" />
      <joint name="square_3_8_rz" />
      <site name="square_3_8_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_8_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_8_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_8_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_9" pos="0.09000180109946156 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_9_x" type="slide" axis="1 0 0" />
      <joint name="square_3_9_y" type="slide" axis="0 1 0" />
      <joint name="square_3_9_rz" />
      <site name="square_3_9_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_9_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_9_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_9_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_10" pos="0.10000200122162395 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_10_x" type="slide" axis="1 0 0" />
      <joint name="square_3_10_y" type="slide" axis="0 1 0" />
      <joint name="square_3_10_rz" />
      <site name="square_3_10_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_10_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_10_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_10_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_11" pos="0.11000220134378635 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_11_x" type="slide" axis="1 0 0" />
      <joint name="square_3_11_y" type="slide" axis="0 1 0" />
      <joint name="square_3_11_rz" />
      <site name="square_3_11_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_11_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_11_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_11_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_12" pos="0.12000240146594875 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_12_x" type="slide" axis="1 0 0" />
      <joint name="square_3_12_y" type="slide" axis="0 1 0" />
      <joint name="square_3_12_rz" />
      <site name="square_3_12_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_12_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_12_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_12_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_13" pos="0.13000260158811114 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_13_x" type="slide" axis="1 0 0" />
      <joint name="square_3_13_y" type="slide" axis="0 1 0" />
      <joint name="square_3_13_rz" />
      <site name="square_3_13_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_13_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_13_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_13_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_14" pos="0.14000280171027354 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_14_x" type="slide" axis="1 0 0" />
      <joint name="square_3_14_y" type="slide" axis="0 1 0" />
      <joint name="square_3_14_rz" />
      <site name="square_3_14_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_14_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_14_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_14_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_15" pos="0.15000300183243592 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_15_x" type="slide" axis="1 0 0" />
      <joint name="square_3_15_y" type="slide" axis="0 1 0" />
      <joint name="square_3_15_rz" />
      <site name="square_3_15_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_15_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_15_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_15_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_16" pos="0.16000320195459833 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_16_x" type="slide" axis="1 0 0" />
      <joint name="square_3_16_y" type="slide" axis="0 1 0" />
      <joint name="square_3_16_rz" />
      <site name="square_3_16_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_16_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_16_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_16_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_17" pos="0.17000340207676073 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_17_x" type="slide" axis="1 0 0" />
      <joint name="square_3_17_y" type="slide" axis="0 1 0" />
      <joint name="square_3_17_rz" />
      <site name="square_3_17_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_17_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_17_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_17_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_18" pos="0.1800036021989231 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_18_x" type="slide" axis="1 0 0" />
      <joint name="square_3_18_y" type="slide" axis="0 1 0" />
      <joint name="square_3_18_rz" />
      <site name="square_3_18_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_18_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_18_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_18_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_19" pos="0.19000380232108552 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_19_x" type="slide" axis="1 0 0" />
      <joint name="square_3_19_y" type="slide" axis="0 1 0" />
      <joint name="square_3_19_rz" />
      <site name="square_3_19_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_19_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_19_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_19_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_20" pos="0.2000040024432479 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_20_x" type="slide" axis="1 0 0" />
      <joint name="square_3_20_y" type="slide" axis="0 1 0" />
      <joint name="square_3_20_rz" />
      <site name="square_3_20_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_20_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_20_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_20_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_21" pos="0.2100042025654103 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_21_x" type="slide" axis="1 0 0" />
      <joint name="square_3_21_y" type="slide" axis="0 1 0" />
      <joint name="square_3_21_rz" />
      <site name="square_3_21_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_21_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_21_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_21_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_22" pos="0.2200044026875727 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_22_x" type="slide" axis="1 0 0" />
      <joint name="square_3_22_y" type="slide" axis="0 1 0" />
      <joint name="square_3_22_rz" />
      <site name="square_3_22_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_22_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_22_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_22_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_23" pos="0.2300046028097351 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_23_x" type="slide" axis="1 0 0" />
      <joint name="square_3_23_y" type="slide" axis="0 1 0" />
      <joint name="square_3_23_rz" />
      <site name="square_3_23_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_23_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_23_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_23_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_24" pos="0.2400048029318975 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_24_x" type="slide" axis="1 0 0" />
      <joint name="square_3_24_y" type="slide" axis="0 1 0" />
      <joint name="square_3_24_rz" />
      <site name="square_3_24_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_24_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_24_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_24_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_25" pos="0.25000500305405987 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_25_x" type="slide" axis="1 0 0" />
      <joint name="square_3_25_y" type="slide" axis="0 1 0" />
      <joint name="square_3_25_rz" />
      <site name="square_3_25_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_25_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_25_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_25_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_26" pos="0.2600052031762223 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_26_x" type="slide" axis="1 0 0" />
      <joint name="square_3_26_y" type="slide" axis="0 1 0" />
      <joint name="square_3_26_rz" />
      <site name="square_3_26_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_26_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_26_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_26_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_27" pos="0.2700054032983847 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_27_x" type="slide" axis="1 0 0" />
      <joint name="square_3_27_y" type="slide" axis="0 1 0" />
      <joint name="square_3_27_rz" />
      <site name="square_3_27_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_27_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_27_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_27_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_28" pos="0.2800056034205471 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_28_x" type="slide" axis="1 0 0" />
      <joint name="square_3_28_y" type="slide" axis="0 1 0" />
      <joint name="square_3_28_rz" />
      <site name="square_3_28_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_28_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_28_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_28_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_29" pos="0.2900058035427095 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_29_x" type="slide" axis="1 0 0" />
      <joint name="square_3_29_y" type="slide" axis="0 1 0" />
      <joint name="square_3_29_rz" />
      <site name="square_3_29_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_29_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_29_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_29_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_30" pos="0.30000600366487185 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_30_x" type="slide" axis="1 0 0" />
      <joint name="square_3_30_y" type="slide" axis="0 1 0" />
      <joint name="square_3_30_rz" />
      <site name="square_3_30_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_30_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_30_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_30_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_31" pos="0.31000620378703425 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_31_x" type="slide" axis="1 0 0" />
      <joint name="square_3_31_y" type="slide" axis="0 1 0" />
      <joint name="square_3_31_rz" />
      <site name="square_3_31_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_31_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_31_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_31_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_32" pos="0.32000640390919666 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_32_x" type="slide" axis="1 0 0" />
      <joint name="square_3_32_y" type="slide" axis="0 1 0" />
      <joint name="square_3_32_rz" />
      <site name="square_3_32_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_32_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_32_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_32_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_33" pos="0.33000660403135906 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_33_x" type="slide" axis="1 0 0" />
      <joint name="square_3_33_y" type="slide" axis="0 1 0" />
      <joint name="square_3_33_rz" />
      <site name="square_3_33_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_33_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_33_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_33_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_34" pos="0.34000680415352147 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_34_x" type="slide" axis="1 0 0" />
      <joint name="square_3_34_y" type="slide" axis="0 1 0" />
      <joint name="square_3_34_rz" />
      <site name="square_3_34_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_34_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_34_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_34_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_35" pos="0.3500070042756838 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_35_x" type="slide" axis="1 0 0" />
      <joint name="square_3_35_y" type="slide" axis="0 1 0" />
      <joint name="square_3_35_rz" />
      <site name="square_3_35_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_35_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_35_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_35_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_36" pos="0.3600072043978462 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_36_x" type="slide" axis="1 0 0" />
      <joint name="square_3_36_y" type="slide" axis="0 1 0" />
      <joint name="square_3_36_rz" />
      <site name="square_3_36_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_36_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_36_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_36_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_37" pos="0.37000740452000863 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_37_x" type="slide" axis="1 0 0" />
      <joint name="square_3_37_y" type="slide" axis="0 1 0" />
      <joint name="square_3_37_rz" />
      <site name="square_3_37_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_37_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_37_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_37_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_3_38" pos="0.38000760464217104 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_38_x" type="slide" axis="1 0 0" />
      <joint name="square_3_38_y" type="slide" axis="0 1 0" />
      <joint name="square_3_38_rz" />
      <site name="square_3_38_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_3_38_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_3_38_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_38_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_3_39" pos="0.39000780476433344 0.030000600366487187 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_3_39_x" type="slide" axis="1 0 0" />
      <site name="square_3_39_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_3_39_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_3_39_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_3_39_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_0" pos="0.0 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_0_x" type="slide" axis="1 0 0" />
      <site name="square_4_0_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_0_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_0_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_0_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_1" pos="0.010000200122162396 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_1_x" type="slide" axis="1 0 0" />
      <joint name="square_4_1_y" type="slide" axis="0 1 0" />
      <joint name="square_4_1_rz" />
      <site name="square_4_1_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_1_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_1_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_1_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_2" pos="0.02000040024432479 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_2_x" type="slide" axis="1 0 0" />
      <joint name="square_4_2_y" type="slide" axis="0 1 0" />
      <joint name="square_4_2_rz" />
      <site name="square_4_2_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_2_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_2_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_2_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_3" pos="0.030000600366487187 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_3_x" type="slide" axis="1 0 0" />
      <joint name="square_4_3_y" type="slide" axis="0 1 0" />
      <joint name="square_4_3_rz" />
      <site name="square_4_3_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_3_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_3_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_3_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_4" pos="0.04000080048864958 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_4_x" type="slide" axis="1 0 0" />
      <joint name="square_4_4_y" type="slide" axis="0 1 0" />
      <joint name="square_4_4_rz" />
      <site name="square_4_4_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_4_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_4_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_4_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_5" pos="0.050001000610811974 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_5_x" type="slide" axis="1 0 0" />
      <joint name="square_4_5_y" type="slide" axis="0 1 0" />
      <joint name="square_4_5_rz" />
      <site name="square_4_5_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_5_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_5_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_5_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_6" pos="0.06000120073297437 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_6_x" type="slide" axis="1 0 0" />
      <joint name="square_4_6_y" type="slide" axis="0 1 0" />
      <joint name="square_4_6_rz" />
      <site name="square_4_6_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_6_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_6_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_6_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_7" pos="0.07000140085513677 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_7_x" type="slide" axis="1 0 0" />
      <joint name="square_4_7_y" type="slide" axis="0 1 0" />
      <joint name="square_4_7_rz" />
      <site name="square_4_7_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_7_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_7_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_7_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_8" pos="0.08000160097729916 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_8_x" type="slide" axis="1 0 0" />
      <joint name="square_4_8_y" type="slide" axis="0 1 0" />
      <joint name="square_4_8_rz" />
      <site name="square_4_8_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_8_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_8_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_8_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_9" pos="0.09000180109946156 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_9_x" type="slide" axis="1 0 0" />
      <joint name="square_4_9_y" type="slide" axis="0 1 0" />
      <joint name="square_4_9_rz" />
      <site name="square_4_9_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_9_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_9_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_9_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_10" pos="0.10000200122162395 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_10_x" type="slide" axis="1 0 0" />
      <joint name="square_4_10_y" type="slide" axis="0 1 0" />
      <joint name="square_4_10_rz" />
      <site name="square_4_10_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_10_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_10_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_10_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_11" pos="0.11000220134378635 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_11_x" type="slide" axis="1 0 0" />
      <joint name="square_4_11_y" type="slide" axis="0 1 0" />
      <joint name="square_4_11_rz" />
      <site name="square_4_11_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_11_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_11_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_11_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_12" pos="0.12000240146594875 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_12_x" type="slide" axis="1 0 0" />
      <joint name="square_4_12_y" type="slide" axis="0 1 0" />
      <joint name="square_4_12_rz" />
      <site name="square_4_12_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_12_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_12_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_12_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_13" pos="0.13000260158811114 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_13_x" type="slide" axis="1 0 0" />
      <joint name="square_4_13_y" type="slide" axis="0 1 0" />
      <joint name="square_4_13_rz" />
      <site name="square_4_13_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_13_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_13_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_13_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_14" pos="0.14000280171027354 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_14_x" type="slide" axis="1 0 0" />
      <joint name="square_4_14_y" type="slide" axis="0 1 0" />
      <joint name="square_4_14_rz" />
      <site name="square_4_14_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_14_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_14_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_14_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_15" pos="0.15000300183243592 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_15_x" type="slide" axis="1 0 0" />
      <joint name="square_4_15_y" type="slide" axis="0 1 0" />
      <joint name="square_4_15_rz" />
      <site name="square_4_15_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_15_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_15_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_15_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_16" pos="0.16000320195459833 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_16_x" type="slide" axis="1 0 0" />
      <joint name="square_4_16_y" type="slide" axis="0 1 0" />
      <joint name="square_4_16_rz" />
      <site name="square_4_16_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_16_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_16_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_16_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_17" pos="0.17000340207676073 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_17_x" type="slide" axis="1 0 0" />
      <joint name="square_4_17_y" type="slide" axis="0 1 0" />
      <joint name="square_4_17_rz" />
      <site name="square_4_17_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_17_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_17_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_17_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_18" pos="0.1800036021989231 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_18_x" type="slide" axis="1 0 0" />
      <joint name="square_4_18_y" type="slide" axis="0 1 0" />
      <joint name="square_4_18_rz" />
      <site name="square_4_18_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_18_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_18_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_18_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_19" pos="0.19000380232108552 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_19_x" type="slide" axis="1 0 0" />
      <joint name="square_4_19_y" type="slide" axis="0 1 0" />
      <joint name="square_4_19_rz" />
      <site name="square_4_19_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_19_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_19_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_19_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_20" pos="0.2000040024432479 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_20_x" type="slide" axis="1 0 0" />
      <joint name="square_4_20_y" type="slide" axis="0 1 0" />
      <joint name="square_4_20_rz" />
      <site name="square_4_20_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_20_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_20_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_20_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_21" pos="0.2100042025654103 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_21_x" type="slide" axis="1 0 0" />
      <joint name="square_4_21_y" type="slide" axis="0 1 0" />
      <joint name="square_4_21_rz" />
      <site name="square_4_21_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_21_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_21_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_21_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_22" pos="0.2200044026875727 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_22_x" type="slide" axis="1 0 0" />
      <joint name="square_4_22_y" type="slide" axis="0 1 0" />
      <joint name="square_4_22_rz" />
      <site name="square_4_22_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_22_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_22_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_22_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_23" pos="0.2300046028097351 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_23_x" type="slide" axis="1 0 0" />
      <joint name="square_4_23_y" type="slide" axis="0 1 0" />
      <joint name="square_4_23_rz" />
      <site name="square_4_23_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_23_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_23_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_23_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_24" pos="0.2400048029318975 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_24_x" type="slide" axis="1 0 0" />
      <joint name="square_4_24_y" type="slide" axis="0 1 0" />
      <joint name="square_4_24_rz" />
      <site name="square_4_24_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_24_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_24_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_24_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_25" pos="0.25000500305405987 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_25_x" type="slide" axis="1 0 0" />
      <joint name="square_4_25_y" type="slide" axis="0 1 0" />
      <joint name="square_4_25_rz" />
      <site name="square_4_25_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_25_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_25_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_25_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_26" pos="0.2600052031762223 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_26_x" type="slide" axis="1 0 0" />
      <joint name="square_4_26_y" type="slide" axis="0 1 0" />
      <joint name="square_4_26_rz" />
      <site name="square_4_26_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_26_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_26_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_26_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_27" pos="0.2700054032983847 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_27_x" type="slide" axis="1 0 0" />
      <joint name="square_4_27_y" type="slide" axis="0 1 0" />
      <joint name="square_4_27_rz" />
      <site name="square_4_27_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_27_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_27_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_27_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_28" pos="0.2800056034205471 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_28_x" type="slide" axis="1 0 0" />
      <joint name="square_4_28_y" type="slide" axis="0 1 0" />
      <joint name="square_4_28_rz" />
      <site name="square_4_28_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_28_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_28_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_28_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_29" pos="0.2900058035427095 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_29_x" type="slide" axis="1 0 0" />
      <joint name="square_4_29_y" type="slide" axis="0 1 0" />
      <joint name="square_4_29_rz" />
      <site name="square_4_29_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_29_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_29_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_29_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_30" pos="0.30000600366487185 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_30_x" type="slide" axis="1 0 0" />
      <joint name="square_4_30_y" type="slide" axis="0 1 0" />
      <joint name="square_4_30_rz" />
      <site name="square_4_30_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_30_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_30_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_30_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_31" pos="0.31000620378703425 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_31_x" type="slide" axis="1 0 0" />
      <joint name="square_4_31_y" type="slide" axis="0 1 0" />
      <joint name="square_4_31_rz" />
      <site name="square_4_31_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_31_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_31_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_31_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_32" pos="0.32000640390919666 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_32_x" type="slide" axis="1 0 0" />
      <joint name="square_4_32_y" type="slide" axis="0 1 0" />
      <joint name="square_4_32_rz" />
      <site name="square_4_32_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_32_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_32_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_32_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_33" pos="0.33000660403135906 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_33_x" type="slide" axis="1 0 0" />
      <joint name="square_4_33_y" type="slide" axis="0 1 0" />
      <joint name="square_4_33_rz" />
      <site name="square_4_33_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_33_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_33_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_33_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_34" pos="0.34000680415352147 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_34_x" type="slide" axis="1 0 0" />
      <joint name="square_4_34_y" type="slide" axis="0 1 0" />
      <joint name="square_4_34_rz" />
      <site name="square_4_34_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_34_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_34_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_34_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_35" pos="0.3500070042756838 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_35_x" type="slide" axis="1 0 0" />
      <joint name="square_4_35_y" type="slide" axis="0 1 0" />
      <joint name="square_4_35_rz" />
      <site name="square_4_35_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_35_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_35_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_35_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_36" pos="0.3600072043978462 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_36_x" type="slide" axis="1 0 0" />
      <joint name="square_4_36_y" type="slide" axis="0 1 0" />
      <joint name="square_4_36_rz" />
      <site name="square_4_36_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_36_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_36_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_36_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_37" pos="0.37000740452000863 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_37_x" type="slide" axis="1 0 0" />
      <joint name="square_4_37_y" type="slide" axis="0 1 0" />
      <joint name="square_4_37_rz" />
      <site name="square_4_37_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_37_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_37_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_37_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_4_38" pos="0.38000760464217104 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_38_x" type="slide" axis="1 0 0" />
      <joint name="square_4_38_y" type="slide" axis="0 1 0" />
      <joint name="square_4_38_rz" />
      <site name="square_4_38_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_38_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_4_38_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_4_38_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_4_39" pos="0.39000780476433344 0.04000080048864958 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_4_39_x" type="slide" axis="1 0 0" />
      <site name="square_4_39_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_4_39_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_4_39_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_4_39_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_0" pos="0.0 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_0_x" type="slide" axis="1 0 0" />
      <site name="square_5_0_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_0_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_0_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_0_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_1" pos="0.010000200122162396 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_1_x" type="slide" axis="1 0 0" />
      <joint name="square_5_1_y" type="slide" axis="0 1 0" />
      <joint name="square_5_1_rz" />
      <site name="square_5_1_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_1_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_1_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_1_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_2" pos="0.02000040024432479 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_2_x" type="slide" axis="1 0 0" />
      <joint name="square_5_2_y" type="slide" axis="0 1 0" />
      <joint name="square_5_2_rz" />
      <site name="square_5_2_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_2_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_2_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_2_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_3" pos="0.030000600366487187 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_3_x" type="slide" axis="1 0 0" />
      <joint name="square_5_3_y" type="slide" axis="0 1 0" />
      <joint name="square_5_3_rz" />
      <site name="square_5_3_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_3_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_3_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_3_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_4" pos="0.04000080048864958 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_4_x" type="slide" axis="1 0 0" />
      <joint name="square_5_4_y" type="slide" axis="0 1 0" />
      <joint name="square_5_4_rz" />
      <site name="square_5_4_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_4_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_4_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_4_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_5" pos="0.050001000610811974 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_5_x" type="slide" axis="1 0 0" />
      <joint name="square_5_5_y" type="slide" axis="0 1 0" />
      <joint name="square_5_5_rz" />
      <site name="square_5_5_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_5_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_5_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_5_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_6" pos="0.06000120073297437 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_6_x" type="slide" axis="1 0 0" />
      <joint name="square_5_6_y" type="slide" axis="0 1 0" />
      <joint name="square_5_6_rz" />
      <site name="square_5_6_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_6_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_6_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_6_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_7" pos="0.07000140085513677 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_7_x" type="slide" axis="1 0 0" />
      <joint name="square_5_7_y" type="slide" axis="0 1 0" />
      <joint name="square_5_7_rz" />
      <site name="square_5_7_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_7_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_7_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_7_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_8" pos="0.08000160097729916 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_8_x" type="slide" axis="1 0 0" />
      <joint name="square_5_8_y" type="slide" axis="0 1 0" />
      <joint name="square_5_8_rz" />
      <site name="square_5_8_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_8_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_8_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_8_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_9" pos="0.09000180109946156 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_9_x" type="slide" axis="1 0 0" />
      <joint name="square_5_9_y" type="slide" axis="0 1 0" />
      <joint name="square_5_9_rz" />
      <site name="square_5_9_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_9_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_9_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_9_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_10" pos="0.10000200122162395 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_10_x" type="slide" axis="1 0 0" />
      <joint name="square_5_10_y" type="slide" axis="0 1 0" />
      <joint name="square_5_10_rz" />
      <site name="square_5_10_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_10_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_10_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_10_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_11" pos="0.11000220134378635 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_11_x" type="slide" axis="1 0 0" />
      <joint name="square_5_11_y" type="slide" axis="0 1 0" />
      <joint name="square_5_11_rz" />
      <site name="square_5_11_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_11_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_11_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_11_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_12" pos="0.12000240146594875 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_12_x" type="slide" axis="1 0 0" />
      <joint name="square_5_12_y" type="slide" axis="0 1 0" />
      <joint name="square_5_12_rz" />
      <site name="square_5_12_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_12_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_12_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_12_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_13" pos="0.13000260158811114 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_13_x" type="slide" axis="1 0 0" />
      <joint name="square_5_13_y" type="slide" axis="0 1 0" />
      <joint name="square_5_13_rz" />
      <site name="square_5_13_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_13_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_13_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_13_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_14" pos="0.14000280171027354 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_14_x" type="slide" axis="1 0 0" />
      <joint name="square_5_14_y" type="slide" axis="0 1 0" />
      <joint name="square_5_14_rz" />
      <site name="square_5_14_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_14_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_14_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_14_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_15" pos="0.15000300183243592 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_15_x" type="slide" axis="1 0 0" />
      <joint name="square_5_15_y" type="slide" axis="0 1 0" />
      <joint name="square_5_15_rz" />
      <site name="square_5_15_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_15_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_15_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_15_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_16" pos="0.16000320195459833 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_16_x" type="slide" axis="1 0 0" />
      <joint name="square_5_16_y" type="slide" axis="0 1 0" />
      <joint name="square_5_16_rz" />
      <site name="square_5_16_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_16_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_16_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_16_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_17" pos="0.17000340207676073 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_17_x" type="slide" axis="1 0 0" />
      <joint name="square_5_17_y" type="slide" axis="0 1 0" />
      <joint name="square_5_17_rz" />
      <site name="square_5_17_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_17_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_17_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_17_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_18" pos="0.1800036021989231 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_18_x" type="slide" axis="1 0 0" />
      <joint name="square_5_18_y" type="slide" axis="0 1 0" />
      <joint name="square_5_18_rz" />
      <site name="square_5_18_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_18_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_18_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_18_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_19" pos="0.19000380232108552 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_19_x" type="slide" axis="1 0 0" />
      <joint name="square_5_19_y" type="slide" axis="0 1 0" />
      <joint name="square_5_19_rz" />
      <site name="square_5_19_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_19_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_19_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_19_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_20" pos="0.2000040024432479 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_20_x" type="slide" axis="1 0 0" />
      <joint name="square_5_20_y" type="slide" axis="0 1 0" />
      <joint name="square_5_20_rz" />
      <site name="square_5_20_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_20_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_20_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_20_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_21" pos="0.2100042025654103 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_21_x" type="slide" axis="1 0 0" />
      <joint name="square_5_21_y" type="slide" axis="0 1 0" />
      <joint name="square_5_21_rz" />
      <site name="square_5_21_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_21_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_21_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_21_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_22" pos="0.2200044026875727 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_22_x" type="slide" axis="1 0 0" />
      <joint name="square_5_22_y" type="slide" axis="0 1 0" />
      <joint name="square_5_22_rz" />
      <site name="square_5_22_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_22_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_22_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_22_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_23" pos="0.2300046028097351 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_23_x" type="slide" axis="1 0 0" />
      <joint name="square_5_23_y" type="slide" axis="0 1 0" />
      <joint name="square_5_23_rz" />
      <site name="square_5_23_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_23_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_23_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_23_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_24" pos="0.2400048029318975 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_24_x" type="slide" axis="1 0 0" />
      <joint name="square_5_24_y" type="slide" axis="0 1 0" />
      <joint name="square_5_24_rz" />
      <site name="square_5_24_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_24_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_24_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_24_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_25" pos="0.25000500305405987 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_25_x" type="slide" axis="1 0 0" />
      <joint name="square_5_25_y" type="slide" axis="0 1 0" />
      <joint name="square_5_25_rz" />
      <site name="square_5_25_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_25_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_25_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_25_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_26" pos="0.2600052031762223 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_26_x" type="slide" axis="1 0 0" />
      <joint name="square_5_26_y" type="slide" axis="0 1 0" />
      <joint name="square_5_26_rz" />
      <site name="square_5_26_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_26_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_26_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_26_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_27" pos="0.2700054032983847 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_27_x" type="slide" axis="1 0 0" />
      <joint name="square_5_27_y" type="slide" axis="0 1 0" />
      <joint name="square_5_27_rz" />
      <site name="square_5_27_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_27_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_27_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_27_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_28" pos="0.2800056034205471 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_28_x" type="slide" axis="1 0 0" />
      <joint name="square_5_28_y" type="slide" axis="0 1 0" />
      <joint name="square_5_28_rz" />
      <site name="square_5_28_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_28_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_28_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_28_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_29" pos="0.2900058035427095 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_29_x" type="slide" axis="1 0 0" />
      <joint name="square_5_29_y" type="slide" axis="0 1 0" />
      <joint name="square_5_29_rz" />
      <site name="square_5_29_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_29_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_29_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_29_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_30" pos="0.30000600366487185 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_30_x" type="slide" axis="1 0 0" />
      <joint name="square_5_30_y" type="slide" axis="0 1 0" />
      <joint name="square_5_30_rz" />
      <site name="square_5_30_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_30_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_30_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_30_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_31" pos="0.31000620378703425 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_31_x" type="slide" axis="1 0 0" />
      <joint name="square_5_31_y" type="slide" axis="0 1 0" />
      <joint name="square_5_31_rz" />
      <site name="square_5_31_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_31_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_31_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_31_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_32" pos="0.32000640390919666 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_32_x" type="slide" axis="1 0 0" />
      <joint name="square_5_32_y" type="slide" axis="0 1 0" />
      <joint name="square_5_32_rz" />
      <site name="square_5_32_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_32_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_32_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_32_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_33" pos="0.33000660403135906 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_33_x" type="slide" axis="1 0 0" />
      <joint name="square_5_33_y" type="slide" axis="0 1 0" />
      <joint name="square_5_33_rz" />
      <site name="square_5_33_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_33_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_33_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_33_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_34" pos="0.34000680415352147 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_34_x" type="slide" axis="1 0 0" />
      <joint name="square_5_34_y" type="slide" axis="0 1 0" />
      <joint name="square_5_34_rz" />
      <site name="square_5_34_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_34_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_34_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_34_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_35" pos="0.3500070042756838 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_35_x" type="slide" axis="1 0 0" />
      <joint name="square_5_35_y" type="slide" axis="0 1 0" />
      <joint name="square_5_35_rz" />
      <site name="square_5_35_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_35_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_35_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_35_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_36" pos="0.3600072043978462 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_36_x" type="slide" axis="1 0 0" />
      <joint name="square_5_36_y" type="slide" axis="0 1 0" />
      <joint name="square_5_36_rz" />
      <site name="square_5_36_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_36_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_36_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_36_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_37" pos="0.37000740452000863 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_37_x" type="slide" axis="1 0 0" />
      <joint name="square_5_37_y" type="slide" axis="0 1 0" />
      <joint name="square_5_37_rz" />
      <site name="square_5_37_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_37_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_37_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_37_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
    </body>
    <body name="square_5_38" pos="0.38000760464217104 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_38_x" type="slide" axis="1 0 0" />
      <joint name="square_5_38_y" type="slide" axis="0 1 0" />
      <joint name="square_5_38_rz" />
      <site name="square_5_38_v0" size="0.0003" pos="0.005000100061081198 -0.002331584950023439 0.0" group="3" />
      <site name="square_5_38_v1" size="0.0003" pos="0.002331584950023439 0.005000100061081198 0.0" group="3" />
      <site name="square_5_38_v2" size="0.0003" pos="-0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_38_v3" size="0.0003" pos="-0.0023315849500234417 -0.005000100061081197 0.0" group="3" />
    </body>
    <body name="square_5_39" pos="0.39000780476433344 0.050001000610811974 0.0">
      <inertial pos="0 0 0" mass="0.002093" diaginertia="1.102166883685121e-08 1.102166883685121e-08 2.204333767370242e-08" />
      <joint name="square_5_39_x" type="slide" axis="1 0 0" />
      <site name="square_5_39_v0" size="0.0003" pos="0.005000100061081198 0.002331584950023439 0.0" group="3" />
      <site name="square_5_39_v1" size="0.0003" pos="-0.002331584950023438 0.005000100061081199 0.0" group="3" />
      <site name="square_5_39_v2" size="0.0003" pos="-0.005000100061081199 -0.0023315849500234378 0.0" group="3" />
      <site name="square_5_39_v3" size="0.0003" pos="0.00233158495002344 -0.005000100061081198 0.0" group="3" />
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
      <joint joint="square_1_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_0" stiffness="19235.0" springlength="0">
      <site site="square_2_0_v0" />
      <site site="square_2_1_v2" />
    </spatial>
    <fixed name="torsion_h_2_0" stiffness="0.0427" springlength="0">
      <joint joint="square_2_1_rz" coef="1" />
    </fixed>
    <spatial name="spring_h_2_1" stiffness="19235.0" springlength="0">
      <site site="square_2_1_v0" />
      <site site="square_2_2_v2" />
    </spatial>
    <fixed name="torsion_h_2_1" stiffness="0.0427" springlength="0">
      <joint joint="square_2_2_rz" coef="1" />
      <joint joint="square_2_1_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_2" stiffness="19235.0" springlength="0">
      <site site="square_2_2_v0" />
      <site site="square_2_3_v2" />
    </spatial>
    <fixed name="torsion_h_2_2" stiffness="0.0427" springlength="0">
      <joint joint="square_2_3_rz" coef="1" />
      <joint joint="square_2_2_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_3" stiffness="19235.0" springlength="0">
      <site site="square_2_3_v0" />
      <site site="square_2_4_v2" />
    </spatial>
    <fixed name="torsion_h_2_3" stiffness="0.0427" springlength="0">
      <joint joint="square_2_4_rz" coef="1" />
      <joint joint="square_2_3_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_4" stiffness="19235.0" springlength="0">
      <site site="square_2_4_v0" />
      <site site="square_2_5_v2" />
    </spatial>
    <fixed name="torsion_h_2_4" stiffness="0.0427" springlength="0">
      <joint joint="square_2_5_rz" coef="1" />
      <joint joint="square_2_4_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_5" stiffness="19235.0" springlength="0">
      <site site="square_2_5_v0" />
      <site site="square_2_6_v2" />
    </spatial>
    <fixed name="torsion_h_2_5" stiffness="0.0427" springlength="0">
      <joint joint="square_2_6_rz" coef="1" />
      <joint joint="square_2_5_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_6" stiffness="19235.0" springlength="0">
      <site site="square_2_6_v0" />
      <site site="square_2_7_v2" />
    </spatial>
    <fixed name="torsion_h_2_6" stiffness="0.0427" springlength="0">
      <joint joint="square_2_7_rz" coef="1" />
      <joint joint="square_2_6_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_7" stiffness="19235.0" springlength="0">
      <site site="square_2_7_v0" />
      <site site="square_2_8_v2" />
    </spatial>
    <fixed name="torsion_h_2_7" stiffness="0.0427" springlength="0">
      <joint joint="square_2_8_rz" coef="1" />
      <joint joint="square_2_7_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_8" stiffness="19235.0" springlength="0">
      <site site="square_2_8_v0" />
      <site site="square_2_9_v2" />
    </spatial>
    <fixed name="torsion_h_2_8" stiffness="0.0427" springlength="0">
      <joint joint="square_2_9_rz" coef="1" />
      <joint joint="square_2_8_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_9" stiffness="19235.0" springlength="0">
      <site site="square_2_9_v0" />
      <site site="square_2_10_v2" />
    </spatial>
    <fixed name="torsion_h_2_9" stiffness="0.0427" springlength="0">
      <joint joint="square_2_10_rz" coef="1" />
      <joint joint="square_2_9_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_10" stiffness="19235.0" springlength="0">
      <site site="square_2_10_v0" />
      <site site="square_2_11_v2" />
    </spatial>
    <fixed name="torsion_h_2_10" stiffness="0.0427" springlength="0">
      <joint joint="square_2_11_rz" coef="1" />
      <joint joint="square_2_10_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_11" stiffness="19235.0" springlength="0">
      <site site="square_2_11_v0" />
      <site site="square_2_12_v2" />
    </spatial>
    <fixed name="torsion_h_2_11" stiffness="0.0427" springlength="0">
      <joint joint="square_2_12_rz" coef="1" />
      <joint joint="square_2_11_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_12" stiffness="19235.0" springlength="0">
      <site site="square_2_12_v0" />
      <site site="square_2_13_v2" />
    </spatial>
    <fixed name="torsion_h_2_12" stiffness="0.0427" springlength="0">
      <joint joint="square_2_13_rz" coef="1" />
      <joint joint="square_2_12_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_13" stiffness="19235.0" springlength="0">
      <site site="square_2_13_v0" />
      <site site="square_2_14_v2" />
    </spatial>
    <fixed name="torsion_h_2_13" stiffness="0.0427" springlength="0">
      <joint joint="square_2_14_rz" coef="1" />
      <joint joint="square_2_13_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_14" stiffness="19235.0" springlength="0">
      <site site="square_2_14_v0" />
      <site site="square_2_15_v2" />
    </spatial>
    <fixed name="torsion_h_2_14" stiffness="0.0427" springlength="0">
      <joint joint="square_2_15_rz" coef="1" />
      <joint joint="square_2_14_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_15" stiffness="19235.0" springlength="0">
      <site site="square_2_15_v0" />
      <site site="square_2_16_v2" />
    </spatial>
    <fixed name="torsion_h_2_15" stiffness="0.0427" springlength="0">
      <joint joint="square_2_16_rz" coef="1" />
      <joint joint="square_2_15_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_16" stiffness="19235.0" springlength="0">
      <site site="square_2_16_v0" />
      <site site="square_2_17_v2" />
    </spatial>
    <fixed name="torsion_h_2_16" stiffness="0.0427" springlength="0">
      <joint joint="square_2_17_rz" coef="1" />
      <joint joint="square_2_16_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_17" stiffness="19235.0" springlength="0">
      <site site="square_2_17_v0" />
      <site site="square_2_18_v2" />
    </spatial>
    <fixed name="torsion_h_2_17" stiffness="0.0427" springlength="0">
      <joint joint="square_2_18_rz" coef="1" />
      <joint joint="square_2_17_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_18" stiffness="19235.0" springlength="0">
      <site site="square_2_18_v0" />
      <site site="square_2_19_v2" />
    </spatial>
    <fixed name="torsion_h_2_18" stiffness="0.0427" springlength="0">
      <joint joint="square_2_19_rz" coef="1" />
      <joint joint="square_2_18_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_19" stiffness="19235.0" springlength="0">
      <site site="square_2_19_v0" />
      <site site="square_2_20_v2" />
    </spatial>
    <fixed name="torsion_h_2_19" stiffness="0.0427" springlength="0">
      <joint joint="square_2_20_rz" coef="1" />
      <joint joint="square_2_19_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_20" stiffness="19235.0" springlength="0">
      <site site="square_2_20_v0" />
      <site site="square_2_21_v2" />
    </spatial>
    <fixed name="torsion_h_2_20" stiffness="0.0427" springlength="0">
      <joint joint="square_2_21_rz" coef="1" />
      <joint joint="square_2_20_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_21" stiffness="19235.0" springlength="0">
      <site site="square_2_21_v0" />
      <site site="square_2_22_v2" />
    </spatial>
    <fixed name="torsion_h_2_21" stiffness="0.0427" springlength="0">
      <joint joint="square_2_22_rz" coef="1" />
      <joint joint="square_2_21_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_22" stiffness="19235.0" springlength="0">
      <site site="square_2_22_v0" />
      <site site="square_2_23_v2" />
    </spatial>
    <fixed name="torsion_h_2_22" stiffness="0.0427" springlength="0">
      <joint joint="square_2_23_rz" coef="1" />
      <joint joint="square_2_22_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_23" stiffness="19235.0" springlength="0">
      <site site="square_2_23_v0" />
      <site site="square_2_24_v2" />
    </spatial>
    <fixed name="torsion_h_2_23" stiffness="0.0427" springlength="0">
      <joint joint="square_2_24_rz" coef="1" />
      <joint joint="square_2_23_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_24" stiffness="19235.0" springlength="0">
      <site site="square_2_24_v0" />
      <site site="square_2_25_v2" />
    </spatial>
    <fixed name="torsion_h_2_24" stiffness="0.0427" springlength="0">
      <joint joint="square_2_25_rz" coef="1" />
      <joint joint="square_2_24_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_25" stiffness="19235.0" springlength="0">
      <site site="square_2_25_v0" />
      <site site="square_2_26_v2" />
    </spatial>
    <fixed name="torsion_h_2_25" stiffness="0.0427" springlength="0">
      <joint joint="square_2_26_rz" coef="1" />
      <joint joint="square_2_25_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_26" stiffness="19235.0" springlength="0">
      <site site="square_2_26_v0" />
      <site site="square_2_27_v2" />
    </spatial>
    <fixed name="torsion_h_2_26" stiffness="0.0427" springlength="0">
      <joint joint="square_2_27_rz" coef="1" />
      <joint joint="square_2_26_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_27" stiffness="19235.0" springlength="0">
      <site site="square_2_27_v0" />
      <site site="square_2_28_v2" />
    </spatial>
    <fixed name="torsion_h_2_27" stiffness="0.0427" springlength="0">
      <joint joint="square_2_28_rz" coef="1" />
      <joint joint="square_2_27_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_28" stiffness="19235.0" springlength="0">
      <site site="square_2_28_v0" />
      <site site="square_2_29_v2" />
    </spatial>
    <fixed name="torsion_h_2_28" stiffness="0.0427" springlength="0">
      <joint joint="square_2_29_rz" coef="1" />
      <joint joint="square_2_28_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_29" stiffness="19235.0" springlength="0">
      <site site="square_2_29_v0" />
      <site site="square_2_30_v2" />
    </spatial>
    <fixed name="torsion_h_2_29" stiffness="0.0427" springlength="0">
      <joint joint="square_2_30_rz" coef="1" />
      <joint joint="square_2_29_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_30" stiffness="19235.0" springlength="0">
      <site site="square_2_30_v0" />
      <site site="square_2_31_v2" />
    </spatial>
    <fixed name="torsion_h_2_30" stiffness="0.0427" springlength="0">
      <joint joint="square_2_31_rz" coef="1" />
      <joint joint="square_2_30_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_31" stiffness="19235.0" springlength="0">
      <site site="square_2_31_v0" />
      <site site="square_2_32_v2" />
    </spatial>
    <fixed name="torsion_h_2_31" stiffness="0.0427" springlength="0">
      <joint joint="square_2_32_rz" coef="1" />
      <joint joint="square_2_31_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_32" stiffness="19235.0" springlength="0">
      <site site="square_2_32_v0" />
      <site site="square_2_33_v2" />
    </spatial>
    <fixed name="torsion_h_2_32" stiffness="0.0427" springlength="0">
      <joint joint="square_2_33_rz" coef="1" />
      <joint joint="square_2_32_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_33" stiffness="19235.0" springlength="0">
      <site site="square_2_33_v0" />
      <site site="square_2_34_v2" />
    </spatial>
    <fixed name="torsion_h_2_33" stiffness="0.0427" springlength="0">
      <joint joint="square_2_34_rz" coef="1" />
      <joint joint="square_2_33_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_34" stiffness="19235.0" springlength="0">
      <site site="square_2_34_v0" />
      <site site="square_2_35_v2" />
    </spatial>
    <fixed name="torsion_h_2_34" stiffness="0.0427" springlength="0">
      <joint joint="square_2_35_rz" coef="1" />
      <joint joint="square_2_34_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_35" stiffness="19235.0" springlength="0">
      <site site="square_2_35_v0" />
      <site site="square_2_36_v2" />
    </spatial>
    <fixed name="torsion_h_2_35" stiffness="0.0427" springlength="0">
      <joint joint="square_2_36_rz" coef="1" />
      <joint joint="square_2_35_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_36" stiffness="19235.0" springlength="0">
      <site site="square_2_36_v0" />
      <site site="square_2_37_v2" />
    </spatial>
    <fixed name="torsion_h_2_36" stiffness="0.0427" springlength="0">
      <joint joint="square_2_37_rz" coef="1" />
      <joint joint="square_2_36_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_37" stiffness="19235.0" springlength="0">
      <site site="square_2_37_v0" />
      <site site="square_2_38_v2" />
    </spatial>
    <fixed name="torsion_h_2_37" stiffness="0.0427" springlength="0">
      <joint joint="square_2_38_rz" coef="1" />
      <joint joint="square_2_37_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_2_38" stiffness="19235.0" springlength="0">
      <site site="square_2_38_v0" />
      <site site="square_2_39_v2" />
    </spatial>
    <fixed name="torsion_h_2_38" stiffness="0.0427" springlength="0">
      <joint joint="square_2_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_0" stiffness="19235.0" springlength="0">
      <site site="square_3_0_v0" />
      <site site="square_3_1_v2" />
    </spatial>
    <fixed name="torsion_h_3_0" stiffness="0.0427" springlength="0">
      <joint joint="square_3_1_rz" coef="1" />
    </fixed>
    <spatial name="spring_h_3_1" stiffness="19235.0" springlength="0">
      <site site="square_3_1_v0" />
      <site site="square_3_2_v2" />
    </spatial>
    <fixed name="torsion_h_3_1" stiffness="0.0427" springlength="0">
      <joint joint="square_3_2_rz" coef="1" />
      <joint joint="square_3_1_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_2" stiffness="19235.0" springlength="0">
      <site site="square_3_2_v0" />
      <site site="square_3_3_v2" />
    </spatial>
    <fixed name="torsion_h_3_2" stiffness="0.0427" springlength="0">
      <joint joint="square_3_3_rz" coef="1" />
      <joint joint="square_3_2_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_3" stiffness="19235.0" springlength="0">
      <site site="square_3_3_v0" />
      <site site="square_3_4_v2" />
    </spatial>
    <fixed name="torsion_h_3_3" stiffness="0.0427" springlength="0">
      <joint joint="square_3_4_rz" coef="1" />
      <joint joint="square_3_3_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_4" stiffness="19235.0" springlength="0">
      <site site="square_3_4_v0" />
      <site site="square_3_5_v2" />
    </spatial>
    <fixed name="torsion_h_3_4" stiffness="0.0427" springlength="0">
      <joint joint="square_3_5_rz" coef="1" />
      <joint joint="square_3_4_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_5" stiffness="19235.0" springlength="0">
      <site site="square_3_5_v0" />
      <site site="square_3_6_v2" />
    </spatial>
    <fixed name="torsion_h_3_5" stiffness="0.0427" springlength="0">
      <joint joint="square_3_6_rz" coef="1" />
      <joint joint="square_3_5_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_6" stiffness="19235.0" springlength="0">
      <site site="square_3_6_v0" />
      <site site="square_3_7_v2" />
    </spatial>
    <fixed name="torsion_h_3_6" stiffness="0.0427" springlength="0">
      <joint joint="square_3_7_rz" coef="1" />
      <joint joint="square_3_6_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_7" stiffness="19235.0" springlength="0">
      <site site="square_3_7_v0" />
      <site site="square_3_8_v2" />
    </spatial>
    <fixed name="torsion_h_3_7" stiffness="0.0427" springlength="0">
      <joint joint="square_3_8_rz" coef="1" />
      <joint joint="square_3_7_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_8" stiffness="19235.0" springlength="0">
      <site site="square_3_8_v0" />
      <site site="square_3_9_v2" />
    </spatial>
    <fixed name="torsion_h_3_8" stiffness="0.0427" springlength="0">
      <joint joint="square_3_9_rz" coef="1" />
      <joint joint="square_3_8_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_9" stiffness="19235.0" springlength="0">
      <site site="square_3_9_v0" />
      <site site="square_3_10_v2" />
    </spatial>
    <fixed name="torsion_h_3_9" stiffness="0.0427" springlength="0">
      <joint joint="square_3_10_rz" coef="1" />
      <joint joint="square_3_9_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_10" stiffness="19235.0" springlength="0">
      <site site="square_3_10_v0" />
      <site site="square_3_11_v2" />
    </spatial>
    <fixed name="torsion_h_3_10" stiffness="0.0427" springlength="0">
      <joint joint="square_3_11_rz" coef="1" />
      <joint joint="square_3_10_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_11" stiffness="19235.0" springlength="0">
      <site site="square_3_11_v0" />
      <site site="square_3_12_v2" />
    </spatial>
    <fixed name="torsion_h_3_11" stiffness="0.0427" springlength="0">
      <joint joint="square_3_12_rz" coef="1" />
      <joint joint="square_3_11_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_12" stiffness="19235.0" springlength="0">
      <site site="square_3_12_v0" />
      <site site="square_3_13_v2" />
    </spatial>
    <fixed name="torsion_h_3_12" stiffness="0.0427" springlength="0">
      <joint joint="square_3_13_rz" coef="1" />
      <joint joint="square_3_12_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_13" stiffness="19235.0" springlength="0">
      <site site="square_3_13_v0" />
      <site site="square_3_14_v2" />
    </spatial>
    <fixed name="torsion_h_3_13" stiffness="0.0427" springlength="0">
      <joint joint="square_3_14_rz" coef="1" />
      <joint joint="square_3_13_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_14" stiffness="19235.0" springlength="0">
      <site site="square_3_14_v0" />
      <site site="square_3_15_v2" />
    </spatial>
    <fixed name="torsion_h_3_14" stiffness="0.0427" springlength="0">
      <joint joint="square_3_15_rz" coef="1" />
      <joint joint="square_3_14_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_15" stiffness="19235.0" springlength="0">
      <site site="square_3_15_v0" />
      <site site="square_3_16_v2" />
    </spatial>
    <fixed name="torsion_h_3_15" stiffness="0.0427" springlength="0">
      <joint joint="square_3_16_rz" coef="1" />
      <joint joint="square_3_15_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_16" stiffness="19235.0" springlength="0">
      <site site="square_3_16_v0" />
      <site site="square_3_17_v2" />
    </spatial>
    <fixed name="torsion_h_3_16" stiffness="0.0427" springlength="0">
      <joint joint="square_3_17_rz" coef="1" />
      <joint joint="square_3_16_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_17" stiffness="19235.0" springlength="0">
      <site site="square_3_17_v0" />
      <site site="square_3_18_v2" />
    </spatial>
    <fixed name="torsion_h_3_17" stiffness="0.0427" springlength="0">
      <joint joint="square_3_18_rz" coef="1" />
      <joint joint="square_3_17_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_18" stiffness="19235.0" springlength="0">
      <site site="square_3_18_v0" />
      <site site="square_3_19_v2" />
    </spatial>
    <fixed name="torsion_h_3_18" stiffness="0.0427" springlength="0">
      <joint joint="square_3_19_rz" coef="1" />
      <joint joint="square_3_18_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_19" stiffness="19235.0" springlength="0">
      <site site="square_3_19_v0" />
      <site site="square_3_20_v2" />
    </spatial>
    <fixed name="torsion_h_3_19" stiffness="0.0427" springlength="0">
      <joint joint="square_3_20_rz" coef="1" />
      <joint joint="square_3_19_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_20" stiffness="19235.0" springlength="0">
      <site site="square_3_20_v0" />
      <site site="square_3_21_v2" />
    </spatial>
    <fixed name="torsion_h_3_20" stiffness="0.0427" springlength="0">
      <joint joint="square_3_21_rz" coef="1" />
      <joint joint="square_3_20_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_21" stiffness="19235.0" springlength="0">
      <site site="square_3_21_v0" />
      <site site="square_3_22_v2" />
    </spatial>
    <fixed name="torsion_h_3_21" stiffness="0.0427" springlength="0">
      <joint joint="square_3_22_rz" coef="1" />
      <joint joint="square_3_21_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_22" stiffness="19235.0" springlength="0">
      <site site="square_3_22_v0" />
      <site site="square_3_23_v2" />
    </spatial>
    <fixed name="torsion_h_3_22" stiffness="0.0427" springlength="0">
      <joint joint="square_3_23_rz" coef="1" />
      <joint joint="square_3_22_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_23" stiffness="19235.0" springlength="0">
      <site site="square_3_23_v0" />
      <site site="square_3_24_v2" />
    </spatial>
    <fixed name="torsion_h_3_23" stiffness="0.0427" springlength="0">
      <joint joint="square_3_24_rz" coef="1" />
      <joint joint="square_3_23_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_24" stiffness="19235.0" springlength="0">
      <site site="square_3_24_v0" />
      <site site="square_3_25_v2" />
    </spatial>
    <fixed name="torsion_h_3_24" stiffness="0.0427" springlength="0">
      <joint joint="square_3_25_rz" coef="1" />
      <joint joint="square_3_24_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_25" stiffness="19235.0" springlength="0">
      <site site="square_3_25_v0" />
      <site site="square_3_26_v2" />
    </spatial>
    <fixed name="torsion_h_3_25" stiffness="0.0427" springlength="0">
      <joint joint="square_3_26_rz" coef="1" />
      <joint joint="square_3_25_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_26" stiffness="19235.0" springlength="0">
      <site site="square_3_26_v0" />
      <site site="square_3_27_v2" />
    </spatial>
    <fixed name="torsion_h_3_26" stiffness="0.0427" springlength="0">
      <joint joint="square_3_27_rz" coef="1" />
      <joint joint="square_3_26_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_27" stiffness="19235.0" springlength="0">
      <site site="square_3_27_v0" />
      <site site="square_3_28_v2" />
    </spatial>
    <fixed name="torsion_h_3_27" stiffness="0.0427" springlength="0">
      <joint joint="square_3_28_rz" coef="1" />
      <joint joint="square_3_27_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_28" stiffness="19235.0" springlength="0">
      <site site="square_3_28_v0" />
      <site site="square_3_29_v2" />
    </spatial>
    <fixed name="torsion_h_3_28" stiffness="0.0427" springlength="0">
      <joint joint="square_3_29_rz" coef="1" />
      <joint joint="square_3_28_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_29" stiffness="19235.0" springlength="0">
      <site site="square_3_29_v0" />
      <site site="square_3_30_v2" />
    </spatial>
    <fixed name="torsion_h_3_29" stiffness="0.0427" springlength="0">
      <joint joint="square_3_30_rz" coef="1" />
      <joint joint="square_3_29_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_30" stiffness="19235.0" springlength="0">
      <site site="square_3_30_v0" />
      <site site="square_3_31_v2" />
    </spatial>
    <fixed name="torsion_h_3_30" stiffness="0.0427" springlength="0">
      <joint joint="square_3_31_rz" coef="1" />
      <joint joint="square_3_30_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_31" stiffness="19235.0" springlength="0">
      <site site="square_3_31_v0" />
      <site site="square_3_32_v2" />
    </spatial>
    <fixed name="torsion_h_3_31" stiffness="0.0427" springlength="0">
      <joint joint="square_3_32_rz" coef="1" />
      <joint joint="square_3_31_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_32" stiffness="19235.0" springlength="0">
      <site site="square_3_32_v0" />
      <site site="square_3_33_v2" />
    </spatial>
    <fixed name="torsion_h_3_32" stiffness="0.0427" springlength="0">
      <joint joint="square_3_33_rz" coef="1" />
      <joint joint="square_3_32_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_33" stiffness="19235.0" springlength="0">
      <site site="square_3_33_v0" />
      <site site="square_3_34_v2" />
    </spatial>
    <fixed name="torsion_h_3_33" stiffness="0.0427" springlength="0">
      <joint joint="square_3_34_rz" coef="1" />
      <joint joint="square_3_33_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_34" stiffness="19235.0" springlength="0">
      <site site="square_3_34_v0" />
      <site site="square_3_35_v2" />
    </spatial>
    <fixed name="torsion_h_3_34" stiffness="0.0427" springlength="0">
      <joint joint="square_3_35_rz" coef="1" />
      <joint joint="square_3_34_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_35" stiffness="19235.0" springlength="0">
      <site site="square_3_35_v0" />
      <site site="square_3_36_v2" />
    </spatial>
    <fixed name="torsion_h_3_35" stiffness="0.0427" springlength="0">
      <joint joint="square_3_36_rz" coef="1" />
      <joint joint="square_3_35_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_36" stiffness="19235.0" springlength="0">
      <site site="square_3_36_v0" />
      <site site="square_3_37_v2" />
    </spatial>
    <fixed name="torsion_h_3_36" stiffness="0.0427" springlength="0">
      <joint joint="square_3_37_rz" coef="1" />
      <joint joint="square_3_36_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_37" stiffness="19235.0" springlength="0">
      <site site="square_3_37_v0" />
      <site site="square_3_38_v2" />
    </spatial>
    <fixed name="torsion_h_3_37" stiffness="0.0427" springlength="0">
      <joint joint="square_3_38_rz" coef="1" />
      <joint joint="square_3_37_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_3_38" stiffness="19235.0" springlength="0">
      <site site="square_3_38_v0" />
      <site site="square_3_39_v2" />
    </spatial>
    <fixed name="torsion_h_3_38" stiffness="0.0427" springlength="0">
      <joint joint="square_3_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_0" stiffness="19235.0" springlength="0">
      <site site="square_4_0_v0" />
      <site site="square_4_1_v2" />
    </spatial>
    <fixed name="torsion_h_4_0" stiffness="0.0427" springlength="0">
      <joint joint="square_4_1_rz" coef="1" />
    </fixed>
    <spatial name="spring_h_4_1" stiffness="19235.0" springlength="0">
      <site site="square_4_1_v0" />
      <site site="square_4_2_v2" />
    </spatial>
    <fixed name="torsion_h_4_1" stiffness="0.0427" springlength="0">
      <joint joint="square_4_2_rz" coef="1" />
      <joint joint="square_4_1_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_2" stiffness="19235.0" springlength="0">
      <site site="square_4_2_v0" />
      <site site="square_4_3_v2" />
    </spatial>
    <fixed name="torsion_h_4_2" stiffness="0.0427" springlength="0">
      <joint joint="square_4_3_rz" coef="1" />
      <joint joint="square_4_2_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_3" stiffness="19235.0" springlength="0">
      <site site="square_4_3_v0" />
      <site site="square_4_4_v2" />
    </spatial>
    <fixed name="torsion_h_4_3" stiffness="0.0427" springlength="0">
      <joint joint="square_4_4_rz" coef="1" />
      <joint joint="square_4_3_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_4" stiffness="19235.0" springlength="0">
      <site site="square_4_4_v0" />
      <site site="square_4_5_v2" />
    </spatial>
    <fixed name="torsion_h_4_4" stiffness="0.0427" springlength="0">
      <joint joint="square_4_5_rz" coef="1" />
      <joint joint="square_4_4_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_5" stiffness="19235.0" springlength="0">
      <site site="square_4_5_v0" />
      <site site="square_4_6_v2" />
    </spatial>
    <fixed name="torsion_h_4_5" stiffness="0.0427" springlength="0">
      <joint joint="square_4_6_rz" coef="1" />
      <joint joint="square_4_5_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_6" stiffness="19235.0" springlength="0">
      <site site="square_4_6_v0" />
      <site site="square_4_7_v2" />
    </spatial>
    <fixed name="torsion_h_4_6" stiffness="0.0427" springlength="0">
      <joint joint="square_4_7_rz" coef="1" />
      <joint joint="square_4_6_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_7" stiffness="19235.0" springlength="0">
      <site site="square_4_7_v0" />
      <site site="square_4_8_v2" />
    </spatial>
    <fixed name="torsion_h_4_7" stiffness="0.0427" springlength="0">
      <joint joint="square_4_8_rz" coef="1" />
      <joint joint="square_4_7_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_8" stiffness="19235.0" springlength="0">
      <site site="square_4_8_v0" />
      <site site="square_4_9_v2" />
    </spatial>
    <fixed name="torsion_h_4_8" stiffness="0.0427" springlength="0">
      <joint joint="square_4_9_rz" coef="1" />
      <joint joint="square_4_8_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_9" stiffness="19235.0" springlength="0">
      <site site="square_4_9_v0" />
      <site site="square_4_10_v2" />
    </spatial>
    <fixed name="torsion_h_4_9" stiffness="0.0427" springlength="0">
      <joint joint="square_4_10_rz" coef="1" />
      <joint joint="square_4_9_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_10" stiffness="19235.0" springlength="0">
      <site site="square_4_10_v0" />
      <site site="square_4_11_v2" />
    </spatial>
    <fixed name="torsion_h_4_10" stiffness="0.0427" springlength="0">
      <joint joint="square_4_11_rz" coef="1" />
      <joint joint="square_4_10_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_11" stiffness="19235.0" springlength="0">
      <site site="square_4_11_v0" />
      <site site="square_4_12_v2" />
    </spatial>
    <fixed name="torsion_h_4_11" stiffness="0.0427" springlength="0">
      <joint joint="square_4_12_rz" coef="1" />
      <joint joint="square_4_11_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_12" stiffness="19235.0" springlength="0">
      <site site="square_4_12_v0" />
      <site site="square_4_13_v2" />
    </spatial>
    <fixed name="torsion_h_4_12" stiffness="0.0427" springlength="0">
      <joint joint="square_4_13_rz" coef="1" />
      <joint joint="square_4_12_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_13" stiffness="19235.0" springlength="0">
      <site site="square_4_13_v0" />
      <site site="square_4_14_v2" />
    </spatial>
    <fixed name="torsion_h_4_13" stiffness="0.0427" springlength="0">
      <joint joint="square_4_14_rz" coef="1" />
      <joint joint="square_4_13_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_14" stiffness="19235.0" springlength="0">
      <site site="square_4_14_v0" />
      <site site="square_4_15_v2" />
    </spatial>
    <fixed name="torsion_h_4_14" stiffness="0.0427" springlength="0">
      <joint joint="square_4_15_rz" coef="1" />
      <joint joint="square_4_14_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_15" stiffness="19235.0" springlength="0">
      <site site="square_4_15_v0" />
      <site site="square_4_16_v2" />
    </spatial>
    <fixed name="torsion_h_4_15" stiffness="0.0427" springlength="0">
      <joint joint="square_4_16_rz" coef="1" />
      <joint joint="square_4_15_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_16" stiffness="19235.0" springlength="0">
      <site site="square_4_16_v0" />
      <site site="square_4_17_v2" />
    </spatial>
    <fixed name="torsion_h_4_16" stiffness="0.0427" springlength="0">
      <joint joint="square_4_17_rz" coef="1" />
      <joint joint="square_4_16_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_17" stiffness="19235.0" springlength="0">
      <site site="square_4_17_v0" />
      <site site="square_4_18_v2" />
    </spatial>
    <fixed name="torsion_h_4_17" stiffness="0.0427" springlength="0">
      <joint joint="square_4_18_rz" coef="1" />
      <joint joint="square_4_17_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_18" stiffness="19235.0" springlength="0">
      <site site="square_4_18_v0" />
      <site site="square_4_19_v2" />
    </spatial>
    <fixed name="torsion_h_4_18" stiffness="0.0427" springlength="0">
      <joint joint="square_4_19_rz" coef="1" />
      <joint joint="square_4_18_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_19" stiffness="19235.0" springlength="0">
      <site site="square_4_19_v0" />
      <site site="square_4_20_v2" />
    </spatial>
    <fixed name="torsion_h_4_19" stiffness="0.0427" springlength="0">
      <joint joint="square_4_20_rz" coef="1" />
      <joint joint="square_4_19_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_20" stiffness="19235.0" springlength="0">
      <site site="square_4_20_v0" />
      <site site="square_4_21_v2" />
    </spatial>
    <fixed name="torsion_h_4_20" stiffness="0.0427" springlength="0">
      <joint joint="square_4_21_rz" coef="1" />
      <joint joint="square_4_20_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_21" stiffness="19235.0" springlength="0">
      <site site="square_4_21_v0" />
      <site site="square_4_22_v2" />
    </spatial>
    <fixed name="torsion_h_4_21" stiffness="0.0427" springlength="0">
      <joint joint="square_4_22_rz" coef="1" />
      <joint joint="square_4_21_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_22" stiffness="19235.0" springlength="0">
      <site site="square_4_22_v0" />
      <site site="square_4_23_v2" />
    </spatial>
    <fixed name="torsion_h_4_22" stiffness="0.0427" springlength="0">
      <joint joint="square_4_23_rz" coef="1" />
      <joint joint="square_4_22_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_23" stiffness="19235.0" springlength="0">
      <site site="square_4_23_v0" />
      <site site="square_4_24_v2" />
    </spatial>
    <fixed name="torsion_h_4_23" stiffness="0.0427" springlength="0">
      <joint joint="square_4_24_rz" coef="1" />
      <joint joint="square_4_23_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_24" stiffness="19235.0" springlength="0">
      <site site="square_4_24_v0" />
      <site site="square_4_25_v2" />
    </spatial>
    <fixed name="torsion_h_4_24" stiffness="0.0427" springlength="0">
      <joint joint="square_4_25_rz" coef="1" />
      <joint joint="square_4_24_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_25" stiffness="19235.0" springlength="0">
      <site site="square_4_25_v0" />
      <site site="square_4_26_v2" />
    </spatial>
    <fixed name="torsion_h_4_25" stiffness="0.0427" springlength="0">
      <joint joint="square_4_26_rz" coef="1" />
      <joint joint="square_4_25_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_26" stiffness="19235.0" springlength="0">
      <site site="square_4_26_v0" />
      <site site="square_4_27_v2" />
    </spatial>
    <fixed name="torsion_h_4_26" stiffness="0.0427" springlength="0">
      <joint joint="square_4_27_rz" coef="1" />
      <joint joint="square_4_26_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_27" stiffness="19235.0" springlength="0">
      <site site="square_4_27_v0" />
      <site site="square_4_28_v2" />
    </spatial>
    <fixed name="torsion_h_4_27" stiffness="0.0427" springlength="0">
      <joint joint="square_4_28_rz" coef="1" />
      <joint joint="square_4_27_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_28" stiffness="19235.0" springlength="0">
      <site site="square_4_28_v0" />
      <site site="square_4_29_v2" />
    </spatial>
    <fixed name="torsion_h_4_28" stiffness="0.0427" springlength="0">
      <joint joint="square_4_29_rz" coef="1" />
      <joint joint="square_4_28_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_29" stiffness="19235.0" springlength="0">
      <site site="square_4_29_v0" />
      <site site="square_4_30_v2" />
    </spatial>
    <fixed name="torsion_h_4_29" stiffness="0.0427" springlength="0">
      <joint joint="square_4_30_rz" coef="1" />
      <joint joint="square_4_29_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_30" stiffness="19235.0" springlength="0">
      <site site="square_4_30_v0" />
      <site site="square_4_31_v2" />
    </spatial>
    <fixed name="torsion_h_4_30" stiffness="0.0427" springlength="0">
      <joint joint="square_4_31_rz" coef="1" />
      <joint joint="square_4_30_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_31" stiffness="19235.0" springlength="0">
      <site site="square_4_31_v0" />
      <site site="square_4_32_v2" />
    </spatial>
    <fixed name="torsion_h_4_31" stiffness="0.0427" springlength="0">
      <joint joint="square_4_32_rz" coef="1" />
      <joint joint="square_4_31_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_32" stiffness="19235.0" springlength="0">
      <site site="square_4_32_v0" />
      <site site="square_4_33_v2" />
    </spatial>
    <fixed name="torsion_h_4_32" stiffness="0.0427" springlength="0">
      <joint joint="square_4_33_rz" coef="1" />
      <joint joint="square_4_32_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_33" stiffness="19235.0" springlength="0">
      <site site="square_4_33_v0" />
      <site site="square_4_34_v2" />
    </spatial>
    <fixed name="torsion_h_4_33" stiffness="0.0427" springlength="0">
      <joint joint="square_4_34_rz" coef="1" />
      <joint joint="square_4_33_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_34" stiffness="19235.0" springlength="0">
      <site site="square_4_34_v0" />
      <site site="square_4_35_v2" />
    </spatial>
    <fixed name="torsion_h_4_34" stiffness="0.0427" springlength="0">
      <joint joint="square_4_35_rz" coef="1" />
      <joint joint="square_4_34_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_35" stiffness="19235.0" springlength="0">
      <site site="square_4_35_v0" />
      <site site="square_4_36_v2" />
    </spatial>
    <fixed name="torsion_h_4_35" stiffness="0.0427" springlength="0">
      <joint joint="square_4_36_rz" coef="1" />
      <joint joint="square_4_35_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_36" stiffness="19235.0" springlength="0">
      <site site="square_4_36_v0" />
      <site site="square_4_37_v2" />
    </spatial>
    <fixed name="torsion_h_4_36" stiffness="0.0427" springlength="0">
      <joint joint="square_4_37_rz" coef="1" />
      <joint joint="square_4_36_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_37" stiffness="19235.0" springlength="0">
      <site site="square_4_37_v0" />
      <site site="square_4_38_v2" />
    </spatial>
    <fixed name="torsion_h_4_37" stiffness="0.0427" springlength="0">
      <joint joint="square_4_38_rz" coef="1" />
      <joint joint="square_4_37_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_4_38" stiffness="19235.0" springlength="0">
      <site site="square_4_38_v0" />
      <site site="square_4_39_v2" />
    </spatial>
    <fixed name="torsion_h_4_38" stiffness="0.0427" springlength="0">
      <joint joint="square_4_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_0" stiffness="19235.0" springlength="0">
      <site site="square_5_0_v0" />
      <site site="square_5_1_v2" />
    </spatial>
    <fixed name="torsion_h_5_0" stiffness="0.0427" springlength="0">
      <joint joint="square_5_1_rz" coef="1" />
    </fixed>
    <spatial name="spring_h_5_1" stiffness="19235.0" springlength="0">
      <site site="square_5_1_v0" />
      <site site="square_5_2_v2" />
    </spatial>
    <fixed name="torsion_h_5_1" stiffness="0.0427" springlength="0">
      <joint joint="square_5_2_rz" coef="1" />
      <joint joint="square_5_1_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_2" stiffness="19235.0" springlength="0">
      <site site="square_5_2_v0" />
      <site site="square_5_3_v2" />
    </spatial>
    <fixed name="torsion_h_5_2" stiffness="0.0427" springlength="0">
      <joint joint="square_5_3_rz" coef="1" />
      <joint joint="square_5_2_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_3" stiffness="19235.0" springlength="0">
      <site site="square_5_3_v0" />
      <site site="square_5_4_v2" />
    </spatial>
    <fixed name="torsion_h_5_3" stiffness="0.0427" springlength="0">
      <joint joint="square_5_4_rz" coef="1" />
      <joint joint="square_5_3_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_4" stiffness="19235.0" springlength="0">
      <site site="square_5_4_v0" />
      <site site="square_5_5_v2" />
    </spatial>
    <fixed name="torsion_h_5_4" stiffness="0.0427" springlength="0">
      <joint joint="square_5_5_rz" coef="1" />
      <joint joint="square_5_4_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_5" stiffness="19235.0" springlength="0">
      <site site="square_5_5_v0" />
      <site site="square_5_6_v2" />
    </spatial>
    <fixed name="torsion_h_5_5" stiffness="0.0427" springlength="0">
      <joint joint="square_5_6_rz" coef="1" />
      <joint joint="square_5_5_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_6" stiffness="19235.0" springlength="0">
      <site site="square_5_6_v0" />
      <site site="square_5_7_v2" />
    </spatial>
    <fixed name="torsion_h_5_6" stiffness="0.0427" springlength="0">
      <joint joint="square_5_7_rz" coef="1" />
      <joint joint="square_5_6_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_7" stiffness="19235.0" springlength="0">
      <site site="square_5_7_v0" />
      <site site="square_5_8_v2" />
    </spatial>
    <fixed name="torsion_h_5_7" stiffness="0.0427" springlength="0">
      <joint joint="square_5_8_rz" coef="1" />
      <joint joint="square_5_7_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_8" stiffness="19235.0" springlength="0">
      <site site="square_5_8_v0" />
      <site site="square_5_9_v2" />
    </spatial>
    <fixed name="torsion_h_5_8" stiffness="0.0427" springlength="0">
      <joint joint="square_5_9_rz" coef="1" />
      <joint joint="square_5_8_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_9" stiffness="19235.0" springlength="0">
      <site site="square_5_9_v0" />
      <site site="square_5_10_v2" />
    </spatial>
    <fixed name="torsion_h_5_9" stiffness="0.0427" springlength="0">
      <joint joint="square_5_10_rz" coef="1" />
      <joint joint="square_5_9_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_10" stiffness="19235.0" springlength="0">
      <site site="square_5_10_v0" />
      <site site="square_5_11_v2" />
    </spatial>
    <fixed name="torsion_h_5_10" stiffness="0.0427" springlength="0">
      <joint joint="square_5_11_rz" coef="1" />
      <joint joint="square_5_10_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_11" stiffness="19235.0" springlength="0">
      <site site="square_5_11_v0" />
      <site site="square_5_12_v2" />
    </spatial>
    <fixed name="torsion_h_5_11" stiffness="0.0427" springlength="0">
      <joint joint="square_5_12_rz" coef="1" />
      <joint joint="square_5_11_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_12" stiffness="19235.0" springlength="0">
      <site site="square_5_12_v0" />
      <site site="square_5_13_v2" />
    </spatial>
    <fixed name="torsion_h_5_12" stiffness="0.0427" springlength="0">
      <joint joint="square_5_13_rz" coef="1" />
      <joint joint="square_5_12_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_13" stiffness="19235.0" springlength="0">
      <site site="square_5_13_v0" />
      <site site="square_5_14_v2" />
    </spatial>
    <fixed name="torsion_h_5_13" stiffness="0.0427" springlength="0">
      <joint joint="square_5_14_rz" coef="1" />
      <joint joint="square_5_13_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_14" stiffness="19235.0" springlength="0">
      <site site="square_5_14_v0" />
      <site site="square_5_15_v2" />
    </spatial>
    <fixed name="torsion_h_5_14" stiffness="0.0427" springlength="0">
      <joint joint="square_5_15_rz" coef="1" />
      <joint joint="square_5_14_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_15" stiffness="19235.0" springlength="0">
      <site site="square_5_15_v0" />
      <site site="square_5_16_v2" />
    </spatial>
    <fixed name="torsion_h_5_15" stiffness="0.0427" springlength="0">
      <joint joint="square_5_16_rz" coef="1" />
      <joint joint="square_5_15_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_16" stiffness="19235.0" springlength="0">
      <site site="square_5_16_v0" />
      <site site="square_5_17_v2" />
    </spatial>
    <fixed name="torsion_h_5_16" stiffness="0.0427" springlength="0">
      <joint joint="square_5_17_rz" coef="1" />
      <joint joint="square_5_16_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_17" stiffness="19235.0" springlength="0">
      <site site="square_5_17_v0" />
      <site site="square_5_18_v2" />
    </spatial>
    <fixed name="torsion_h_5_17" stiffness="0.0427" springlength="0">
      <joint joint="square_5_18_rz" coef="1" />
      <joint joint="square_5_17_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_18" stiffness="19235.0" springlength="0">
      <site site="square_5_18_v0" />
      <site site="square_5_19_v2" />
    </spatial>
    <fixed name="torsion_h_5_18" stiffness="0.0427" springlength="0">
      <joint joint="square_5_19_rz" coef="1" />
      <joint joint="square_5_18_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_19" stiffness="19235.0" springlength="0">
      <site site="square_5_19_v0" />
      <site site="square_5_20_v2" />
    </spatial>
    <fixed name="torsion_h_5_19" stiffness="0.0427" springlength="0">
      <joint joint="square_5_20_rz" coef="1" />
      <joint joint="square_5_19_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_20" stiffness="19235.0" springlength="0">
      <site site="square_5_20_v0" />
      <site site="square_5_21_v2" />
    </spatial>
    <fixed name="torsion_h_5_20" stiffness="0.0427" springlength="0">
      <joint joint="square_5_21_rz" coef="1" />
      <joint joint="square_5_20_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_21" stiffness="19235.0" springlength="0">
      <site site="square_5_21_v0" />
      <site site="square_5_22_v2" />
    </spatial>
    <fixed name="torsion_h_5_21" stiffness="0.0427" springlength="0">
      <joint joint="square_5_22_rz" coef="1" />
      <joint joint="square_5_21_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_22" stiffness="19235.0" springlength="0">
      <site site="square_5_22_v0" />
      <site site="square_5_23_v2" />
    </spatial>
    <fixed name="torsion_h_5_22" stiffness="0.0427" springlength="0">
      <joint joint="square_5_23_rz" coef="1" />
      <joint joint="square_5_22_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_23" stiffness="19235.0" springlength="0">
      <site site="square_5_23_v0" />
      <site site="square_5_24_v2" />
    </spatial>
    <fixed name="torsion_h_5_23" stiffness="0.0427" springlength="0">
      <joint joint="square_5_24_rz" coef="1" />
      <joint joint="square_5_23_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_24" stiffness="19235.0" springlength="0">
      <site site="square_5_24_v0" />
      <site site="square_5_25_v2" />
    </spatial>
    <fixed name="torsion_h_5_24" stiffness="0.0427" springlength="0">
      <joint joint="square_5_25_rz" coef="1" />
      <joint joint="square_5_24_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_25" stiffness="19235.0" springlength="0">
      <site site="square_5_25_v0" />
      <site site="square_5_26_v2" />
    </spatial>
    <fixed name="torsion_h_5_25" stiffness="0.0427" springlength="0">
      <joint joint="square_5_26_rz" coef="1" />
      <joint joint="square_5_25_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_26" stiffness="19235.0" springlength="0">
      <site site="square_5_26_v0" />
      <site site="square_5_27_v2" />
    </spatial>
    <fixed name="torsion_h_5_26" stiffness="0.0427" springlength="0">
      <joint joint="square_5_27_rz" coef="1" />
      <joint joint="square_5_26_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_27" stiffness="19235.0" springlength="0">
      <site site="square_5_27_v0" />
      <site site="square_5_28_v2" />
    </spatial>
    <fixed name="torsion_h_5_27" stiffness="0.0427" springlength="0">
      <joint joint="square_5_28_rz" coef="1" />
      <joint joint="square_5_27_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_28" stiffness="19235.0" springlength="0">
      <site site="square_5_28_v0" />
      <site site="square_5_29_v2" />
    </spatial>
    <fixed name="torsion_h_5_28" stiffness="0.0427" springlength="0">
      <joint joint="square_5_29_rz" coef="1" />
      <joint joint="square_5_28_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_29" stiffness="19235.0" springlength="0">
      <site site="square_5_29_v0" />
      <site site="square_5_30_v2" />
    </spatial>
    <fixed name="torsion_h_5_29" stiffness="0.0427" springlength="0">
      <joint joint="square_5_30_rz" coef="1" />
      <joint joint="square_5_29_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_30" stiffness="19235.0" springlength="0">
      <site site="square_5_30_v0" />
      <site site="square_5_31_v2" />
    </spatial>
    <fixed name="torsion_h_5_30" stiffness="0.0427" springlength="0">
      <joint joint="square_5_31_rz" coef="1" />
      <joint joint="square_5_30_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_31" stiffness="19235.0" springlength="0">
      <site site="square_5_31_v0" />
      <site site="square_5_32_v2" />
    </spatial>
    <fixed name="torsion_h_5_31" stiffness="0.0427" springlength="0">
      <joint joint="square_5_32_rz" coef="1" />
      <joint joint="square_5_31_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_32" stiffness="19235.0" springlength="0">
      <site site="square_5_32_v0" />
      <site site="square_5_33_v2" />
    </spatial>
    <fixed name="torsion_h_5_32" stiffness="0.0427" springlength="0">
      <joint joint="square_5_33_rz" coef="1" />
      <joint joint="square_5_32_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_33" stiffness="19235.0" springlength="0">
      <site site="square_5_33_v0" />
      <site site="square_5_34_v2" />
    </spatial>
    <fixed name="torsion_h_5_33" stiffness="0.0427" springlength="0">
      <joint joint="square_5_34_rz" coef="1" />
      <joint joint="square_5_33_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_34" stiffness="19235.0" springlength="0">
      <site site="square_5_34_v0" />
      <site site="square_5_35_v2" />
    </spatial>
    <fixed name="torsion_h_5_34" stiffness="0.0427" springlength="0">
      <joint joint="square_5_35_rz" coef="1" />
      <joint joint="square_5_34_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_35" stiffness="19235.0" springlength="0">
      <site site="square_5_35_v0" />
      <site site="square_5_36_v2" />
    </spatial>
    <fixed name="torsion_h_5_35" stiffness="0.0427" springlength="0">
      <joint joint="square_5_36_rz" coef="1" />
      <joint joint="square_5_35_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_36" stiffness="19235.0" springlength="0">
      <site site="square_5_36_v0" />
      <site site="square_5_37_v2" />
    </spatial>
    <fixed name="torsion_h_5_36" stiffness="0.0427" springlength="0">
      <joint joint="square_5_37_rz" coef="1" />
      <joint joint="square_5_36_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_37" stiffness="19235.0" springlength="0">
      <site site="square_5_37_v0" />
      <site site="square_5_38_v2" />
    </spatial>
    <fixed name="torsion_h_5_37" stiffness="0.0427" springlength="0">
      <joint joint="square_5_38_rz" coef="1" />
      <joint joint="square_5_37_rz" coef="-1" />
    </fixed>
    <spatial name="spring_h_5_38" stiffness="19235.0" springlength="0">
      <site site="square_5_38_v0" />
      <site site="square_5_39_v2" />
    </spatial>
    <fixed name="torsion_h_5_38" stiffness="0.0427" springlength="0">
      <joint joint="square_5_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_0" stiffness="19235.0" springlength="0">
      <site site="square_0_0_v1" />
      <site site="square_1_0_v3" />
    </spatial>
    <spatial name="spring_v_0_1" stiffness="19235.0" springlength="0">
      <site site="square_0_1_v1" />
      <site site="square_1_1_v3" />
    </spatial>
    <fixed name="torsion_v_0_1" stiffness="0.0427" springlength="0">
      <joint joint="square_1_1_rz" coef="1" />
      <joint joint="square_0_1_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_2" stiffness="19235.0" springlength="0">
      <site site="square_0_2_v1" />
      <site site="square_1_2_v3" />
    </spatial>
    <fixed name="torsion_v_0_2" stiffness="0.0427" springlength="0">
      <joint joint="square_1_2_rz" coef="1" />
      <joint joint="square_0_2_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_3" stiffness="19235.0" springlength="0">
      <site site="square_0_3_v1" />
      <site site="square_1_3_v3" />
    </spatial>
    <fixed name="torsion_v_0_3" stiffness="0.0427" springlength="0">
      <joint joint="square_1_3_rz" coef="1" />
      <joint joint="square_0_3_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_4" stiffness="19235.0" springlength="0">
      <site site="square_0_4_v1" />
      <site site="square_1_4_v3" />
    </spatial>
    <fixed name="torsion_v_0_4" stiffness="0.0427" springlength="0">
      <joint joint="square_1_4_rz" coef="1" />
      <joint joint="square_0_4_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_5" stiffness="19235.0" springlength="0">
      <site site="square_0_5_v1" />
      <site site="square_1_5_v3" />
    </spatial>
    <fixed name="torsion_v_0_5" stiffness="0.0427" springlength="0">
      <joint joint="square_1_5_rz" coef="1" />
      <joint joint="square_0_5_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_6" stiffness="19235.0" springlength="0">
      <site site="square_0_6_v1" />
      <site site="square_1_6_v3" />
    </spatial>
    <fixed name="torsion_v_0_6" stiffness="0.0427" springlength="0">
      <joint joint="square_1_6_rz" coef="1" />
      <joint joint="square_0_6_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_7" stiffness="19235.0" springlength="0">
      <site site="square_0_7_v1" />
      <site site="square_1_7_v3" />
    </spatial>
    <fixed name="torsion_v_0_7" stiffness="0.0427" springlength="0">
      <joint joint="square_1_7_rz" coef="1" />
      <joint joint="square_0_7_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_8" stiffness="19235.0" springlength="0">
      <site site="square_0_8_v1" />
      <site site="square_1_8_v3" />
    </spatial>
    <fixed name="torsion_v_0_8" stiffness="0.0427" springlength="0">
      <joint joint="square_1_8_rz" coef="1" />
      <joint joint="square_0_8_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_9" stiffness="19235.0" springlength="0">
      <site site="square_0_9_v1" />
      <site site="square_1_9_v3" />
    </spatial>
    <fixed name="torsion_v_0_9" stiffness="0.0427" springlength="0">
      <joint joint="square_1_9_rz" coef="1" />
      <joint joint="square_0_9_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_10" stiffness="19235.0" springlength="0">
      <site site="square_0_10_v1" />
      <site site="square_1_10_v3" />
    </spatial>
    <fixed name="torsion_v_0_10" stiffness="0.0427" springlength="0">
      <joint joint="square_1_10_rz" coef="1" />
      <joint joint="square_0_10_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_11" stiffness="19235.0" springlength="0">
      <site site="square_0_11_v1" />
      <site site="square_1_11_v3" />
    </spatial>
    <fixed name="torsion_v_0_11" stiffness="0.0427" springlength="0">
      <joint joint="square_1_11_rz" coef="1" />
      <joint joint="square_0_11_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_12" stiffness="19235.0" springlength="0">
      <site site="square_0_12_v1" />
      <site site="square_1_12_v3" />
    </spatial>
    <fixed name="torsion_v_0_12" stiffness="0.0427" springlength="0">
      <joint joint="square_1_12_rz" coef="1" />
      <joint joint="square_0_12_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_13" stiffness="19235.0" springlength="0">
      <site site="square_0_13_v1" />
      <site site="square_1_13_v3" />
    </spatial>
    <fixed name="torsion_v_0_13" stiffness="0.0427" springlength="0">
      <joint joint="square_1_13_rz" coef="1" />
      <joint joint="square_0_13_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_14" stiffness="19235.0" springlength="0">
      <site site="square_0_14_v1" />
      <site site="square_1_14_v3" />
    </spatial>
    <fixed name="torsion_v_0_14" stiffness="0.0427" springlength="0">
      <joint joint="square_1_14_rz" coef="1" />
      <joint joint="square_0_14_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_15" stiffness="19235.0" springlength="0">
      <site site="square_0_15_v1" />
      <site site="square_1_15_v3" />
    </spatial>
    <fixed name="torsion_v_0_15" stiffness="0.0427" springlength="0">
      <joint joint="square_1_15_rz" coef="1" />
      <joint joint="square_0_15_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_16" stiffness="19235.0" springlength="0">
      <site site="square_0_16_v1" />
      <site site="square_1_16_v3" />
    </spatial>
    <fixed name="torsion_v_0_16" stiffness="0.0427" springlength="0">
      <joint joint="square_1_16_rz" coef="1" />
      <joint joint="square_0_16_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_17" stiffness="19235.0" springlength="0">
      <site site="square_0_17_v1" />
      <site site="square_1_17_v3" />
    </spatial>
    <fixed name="torsion_v_0_17" stiffness="0.0427" springlength="0">
      <joint joint="square_1_17_rz" coef="1" />
      <joint joint="square_0_17_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_18" stiffness="19235.0" springlength="0">
      <site site="square_0_18_v1" />
      <site site="square_1_18_v3" />
    </spatial>
    <fixed name="torsion_v_0_18" stiffness="0.0427" springlength="0">
      <joint joint="square_1_18_rz" coef="1" />
      <joint joint="square_0_18_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_19" stiffness="19235.0" springlength="0">
      <site site="square_0_19_v1" />
      <site site="square_1_19_v3" />
    </spatial>
    <fixed name="torsion_v_0_19" stiffness="0.0427" springlength="0">
      <joint joint="square_1_19_rz" coef="1" />
      <joint joint="square_0_19_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_20" stiffness="19235.0" springlength="0">
      <site site="square_0_20_v1" />
      <site site="square_1_20_v3" />
    </spatial>
    <fixed name="torsion_v_0_20" stiffness="0.0427" springlength="0">
      <joint joint="square_1_20_rz" coef="1" />
      <joint joint="square_0_20_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_21" stiffness="19235.0" springlength="0">
      <site site="square_0_21_v1" />
      <site site="square_1_21_v3" />
    </spatial>
    <fixed name="torsion_v_0_21" stiffness="0.0427" springlength="0">
      <joint joint="square_1_21_rz" coef="1" />
      <joint joint="square_0_21_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_22" stiffness="19235.0" springlength="0">
      <site site="square_0_22_v1" />
      <site site="square_1_22_v3" />
    </spatial>
    <fixed name="torsion_v_0_22" stiffness="0.0427" springlength="0">
      <joint joint="square_1_22_rz" coef="1" />
      <joint joint="square_0_22_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_23" stiffness="19235.0" springlength="0">
      <site site="square_0_23_v1" />
      <site site="square_1_23_v3" />
    </spatial>
    <fixed name="torsion_v_0_23" stiffness="0.0427" springlength="0">
      <joint joint="square_1_23_rz" coef="1" />
      <joint joint="square_0_23_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_24" stiffness="19235.0" springlength="0">
      <site site="square_0_24_v1" />
      <site site="square_1_24_v3" />
    </spatial>
    <fixed name="torsion_v_0_24" stiffness="0.0427" springlength="0">
      <joint joint="square_1_24_rz" coef="1" />
      <joint joint="square_0_24_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_25" stiffness="19235.0" springlength="0">
      <site site="square_0_25_v1" />
      <site site="square_1_25_v3" />
    </spatial>
    <fixed name="torsion_v_0_25" stiffness="0.0427" springlength="0">
      <joint joint="square_1_25_rz" coef="1" />
      <joint joint="square_0_25_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_26" stiffness="19235.0" springlength="0">
      <site site="square_0_26_v1" />
      <site site="square_1_26_v3" />
    </spatial>
    <fixed name="torsion_v_0_26" stiffness="0.0427" springlength="0">
      <joint joint="square_1_26_rz" coef="1" />
      <joint joint="square_0_26_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_27" stiffness="19235.0" springlength="0">
      <site site="square_0_27_v1" />
      <site site="square_1_27_v3" />
    </spatial>
    <fixed name="torsion_v_0_27" stiffness="0.0427" springlength="0">
      <joint joint="square_1_27_rz" coef="1" />
      <joint joint="square_0_27_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_28" stiffness="19235.0" springlength="0">
      <site site="square_0_28_v1" />
      <site site="square_1_28_v3" />
    </spatial>
    <fixed name="torsion_v_0_28" stiffness="0.0427" springlength="0">
      <joint joint="square_1_28_rz" coef="1" />
      <joint joint="square_0_28_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_29" stiffness="19235.0" springlength="0">
      <site site="square_0_29_v1" />
      <site site="square_1_29_v3" />
    </spatial>
    <fixed name="torsion_v_0_29" stiffness="0.0427" springlength="0">
      <joint joint="square_1_29_rz" coef="1" />
      <joint joint="square_0_29_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_30" stiffness="19235.0" springlength="0">
      <site site="square_0_30_v1" />
      <site site="square_1_30_v3" />
    </spatial>
    <fixed name="torsion_v_0_30" stiffness="0.0427" springlength="0">
      <joint joint="square_1_30_rz" coef="1" />
      <joint joint="square_0_30_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_31" stiffness="19235.0" springlength="0">
      <site site="square_0_31_v1" />
      <site site="square_1_31_v3" />
    </spatial>
    <fixed name="torsion_v_0_31" stiffness="0.0427" springlength="0">
      <joint joint="square_1_31_rz" coef="1" />
      <joint joint="square_0_31_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_32" stiffness="19235.0" springlength="0">
      <site site="square_0_32_v1" />
      <site site="square_1_32_v3" />
    </spatial>
    <fixed name="torsion_v_0_32" stiffness="0.0427" springlength="0">
      <joint joint="square_1_32_rz" coef="1" />
      <joint joint="square_0_32_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_33" stiffness="19235.0" springlength="0">
      <site site="square_0_33_v1" />
      <site site="square_1_33_v3" />
    </spatial>
    <fixed name="torsion_v_0_33" stiffness="0.0427" springlength="0">
      <joint joint="square_1_33_rz" coef="1" />
      <joint joint="square_0_33_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_34" stiffness="19235.0" springlength="0">
      <site site="square_0_34_v1" />
      <site site="square_1_34_v3" />
    </spatial>
    <fixed name="torsion_v_0_34" stiffness="0.0427" springlength="0">
      <joint joint="square_1_34_rz" coef="1" />
      <joint joint="square_0_34_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_35" stiffness="19235.0" springlength="0">
      <site site="square_0_35_v1" />
      <site site="square_1_35_v3" />
    </spatial>
    <fixed name="torsion_v_0_35" stiffness="0.0427" springlength="0">
      <joint joint="square_1_35_rz" coef="1" />
      <joint joint="square_0_35_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_36" stiffness="19235.0" springlength="0">
      <site site="square_0_36_v1" />
      <site site="square_1_36_v3" />
    </spatial>
    <fixed name="torsion_v_0_36" stiffness="0.0427" springlength="0">
      <joint joint="square_1_36_rz" coef="1" />
      <joint joint="square_0_36_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_37" stiffness="19235.0" springlength="0">
      <site site="square_0_37_v1" />
      <site site="square_1_37_v3" />
    </spatial>
    <fixed name="torsion_v_0_37" stiffness="0.0427" springlength="0">
      <joint joint="square_1_37_rz" coef="1" />
      <joint joint="square_0_37_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_38" stiffness="19235.0" springlength="0">
      <site site="square_0_38_v1" />
      <site site="square_1_38_v3" />
    </spatial>
    <fixed name="torsion_v_0_38" stiffness="0.0427" springlength="0">
      <joint joint="square_1_38_rz" coef="1" />
      <joint joint="square_0_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_0_39" stiffness="19235.0" springlength="0">
      <site site="square_0_39_v1" />
      <site site="square_1_39_v3" />
    </spatial>
    <spatial name="spring_v_1_0" stiffness="19235.0" springlength="0">
      <site site="square_1_0_v1" />
      <site site="square_2_0_v3" />
    </spatial>
    <spatial name="spring_v_1_1" stiffness="19235.0" springlength="0">
      <site site="square_1_1_v1" />
      <site site="square_2_1_v3" />
    </spatial>
    <fixed name="torsion_v_1_1" stiffness="0.0427" springlength="0">
      <joint joint="square_2_1_rz" coef="1" />
      <joint joint="square_1_1_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_2" stiffness="19235.0" springlength="0">
      <site site="square_1_2_v1" />
      <site site="square_2_2_v3" />
    </spatial>
    <fixed name="torsion_v_1_2" stiffness="0.0427" springlength="0">
      <joint joint="square_2_2_rz" coef="1" />
      <joint joint="square_1_2_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_3" stiffness="19235.0" springlength="0">
      <site site="square_1_3_v1" />
      <site site="square_2_3_v3" />
    </spatial>
    <fixed name="torsion_v_1_3" stiffness="0.0427" springlength="0">
      <joint joint="square_2_3_rz" coef="1" />
      <joint joint="square_1_3_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_4" stiffness="19235.0" springlength="0">
      <site site="square_1_4_v1" />
      <site site="square_2_4_v3" />
    </spatial>
    <fixed name="torsion_v_1_4" stiffness="0.0427" springlength="0">
      <joint joint="square_2_4_rz" coef="1" />
      <joint joint="square_1_4_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_5" stiffness="19235.0" springlength="0">
      <site site="square_1_5_v1" />
      <site site="square_2_5_v3" />
    </spatial>
    <fixed name="torsion_v_1_5" stiffness="0.0427" springlength="0">
      <joint joint="square_2_5_rz" coef="1" />
      <joint joint="square_1_5_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_6" stiffness="19235.0" springlength="0">
      <site site="square_1_6_v1" />
      <site site="square_2_6_v3" />
    </spatial>
    <fixed name="torsion_v_1_6" stiffness="0.0427" springlength="0">
      <joint joint="square_2_6_rz" coef="1" />
      <joint joint="square_1_6_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_7" stiffness="19235.0" springlength="0">
      <site site="square_1_7_v1" />
      <site site="square_2_7_v3" />
    </spatial>
    <fixed name="torsion_v_1_7" stiffness="0.0427" springlength="0">
      <joint joint="square_2_7_rz" coef="1" />
      <joint joint="square_1_7_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_8" stiffness="19235.0" springlength="0">
      <site site="square_1_8_v1" />
      <site site="square_2_8_v3" />
    </spatial>
    <fixed name="torsion_v_1_8" stiffness="0.0427" springlength="0">
      <joint joint="square_2_8_rz" coef="1" />
      <joint joint="square_1_8_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_9" stiffness="19235.0" springlength="0">
      <site site="square_1_9_v1" />
      <site site="square_2_9_v3" />
    </spatial>
    <fixed name="torsion_v_1_9" stiffness="0.0427" springlength="0">
      <joint joint="square_2_9_rz" coef="1" />
      <joint joint="square_1_9_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_10" stiffness="19235.0" springlength="0">
      <site site="square_1_10_v1" />
      <site site="square_2_10_v3" />
    </spatial>
    <fixed name="torsion_v_1_10" stiffness="0.0427" springlength="0">
      <joint joint="square_2_10_rz" coef="1" />
      <joint joint="square_1_10_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_11" stiffness="19235.0" springlength="0">
      <site site="square_1_11_v1" />
      <site site="square_2_11_v3" />
    </spatial>
    <fixed name="torsion_v_1_11" stiffness="0.0427" springlength="0">
      <joint joint="square_2_11_rz" coef="1" />
      <joint joint="square_1_11_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_12" stiffness="19235.0" springlength="0">
      <site site="square_1_12_v1" />
      <site site="square_2_12_v3" />
    </spatial>
    <fixed name="torsion_v_1_12" stiffness="0.0427" springlength="0">
      <joint joint="square_2_12_rz" coef="1" />
      <joint joint="square_1_12_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_13" stiffness="19235.0" springlength="0">
      <site site="square_1_13_v1" />
      <site site="square_2_13_v3" />
    </spatial>
    <fixed name="torsion_v_1_13" stiffness="0.0427" springlength="0">
      <joint joint="square_2_13_rz" coef="1" />
      <joint joint="square_1_13_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_14" stiffness="19235.0" springlength="0">
      <site site="square_1_14_v1" />
      <site site="square_2_14_v3" />
    </spatial>
    <fixed name="torsion_v_1_14" stiffness="0.0427" springlength="0">
      <joint joint="square_2_14_rz" coef="1" />
      <joint joint="square_1_14_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_15" stiffness="19235.0" springlength="0">
      <site site="square_1_15_v1" />
      <site site="square_2_15_v3" />
    </spatial>
    <fixed name="torsion_v_1_15" stiffness="0.0427" springlength="0">
      <joint joint="square_2_15_rz" coef="1" />
      <joint joint="square_1_15_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_16" stiffness="19235.0" springlength="0">
      <site site="square_1_16_v1" />
      <site site="square_2_16_v3" />
    </spatial>
    <fixed name="torsion_v_1_16" stiffness="0.0427" springlength="0">
      <joint joint="square_2_16_rz" coef="1" />
      <joint joint="square_1_16_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_17" stiffness="19235.0" springlength="0">
      <site site="square_1_17_v1" />
      <site site="square_2_17_v3" />
    </spatial>
    <fixed name="torsion_v_1_17" stiffness="0.0427" springlength="0">
      <joint joint="square_2_17_rz" coef="1" />
      <joint joint="square_1_17_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_18" stiffness="19235.0" springlength="0">
      <site site="square_1_18_v1" />
      <site site="square_2_18_v3" />
    </spatial>
    <fixed name="torsion_v_1_18" stiffness="0.0427" springlength="0">
      <joint joint="square_2_18_rz" coef="1" />
      <joint joint="square_1_18_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_19" stiffness="19235.0" springlength="0">
      <site site="square_1_19_v1" />
      <site site="square_2_19_v3" />
    </spatial>
    <fixed name="torsion_v_1_19" stiffness="0.0427" springlength="0">
      <joint joint="square_2_19_rz" coef="1" />
      <joint joint="square_1_19_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_20" stiffness="19235.0" springlength="0">
      <site site="square_1_20_v1" />
      <site site="square_2_20_v3" />
    </spatial>
    <fixed name="torsion_v_1_20" stiffness="0.0427" springlength="0">
      <joint joint="square_2_20_rz" coef="1" />
      <joint joint="square_1_20_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_21" stiffness="19235.0" springlength="0">
      <site site="square_1_21_v1" />
      <site site="square_2_21_v3" />
    </spatial>
    <fixed name="torsion_v_1_21" stiffness="0.0427" springlength="0">
      <joint joint="square_2_21_rz" coef="1" />
      <joint joint="square_1_21_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_22" stiffness="19235.0" springlength="0">
      <site site="square_1_22_v1" />
      <site site="square_2_22_v3" />
    </spatial>
    <fixed name="torsion_v_1_22" stiffness="0.0427" springlength="0">
      <joint joint="square_2_22_rz" coef="1" />
      <joint joint="square_1_22_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_23" stiffness="19235.0" springlength="0">
      <site site="square_1_23_v1" />
      <site site="square_2_23_v3" />
    </spatial>
    <fixed name="torsion_v_1_23" stiffness="0.0427" springlength="0">
      <joint joint="square_2_23_rz" coef="1" />
      <joint joint="square_1_23_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_24" stiffness="19235.0" springlength="0">
      <site site="square_1_24_v1" />
      <site site="square_2_24_v3" />
    </spatial>
    <fixed name="torsion_v_1_24" stiffness="0.0427" springlength="0">
      <joint joint="square_2_24_rz" coef="1" />
      <joint joint="square_1_24_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_25" stiffness="19235.0" springlength="0">
      <site site="square_1_25_v1" />
      <site site="square_2_25_v3" />
    </spatial>
    <fixed name="torsion_v_1_25" stiffness="0.0427" springlength="0">
      <joint joint="square_2_25_rz" coef="1" />
      <joint joint="square_1_25_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_26" stiffness="19235.0" springlength="0">
      <site site="square_1_26_v1" />
      <site site="square_2_26_v3" />
    </spatial>
    <fixed name="torsion_v_1_26" stiffness="0.0427" springlength="0">
      <joint joint="square_2_26_rz" coef="1" />
      <joint joint="square_1_26_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_27" stiffness="19235.0" springlength="0">
      <site site="square_1_27_v1" />
      <site site="square_2_27_v3" />
    </spatial>
    <fixed name="torsion_v_1_27" stiffness="0.0427" springlength="0">
      <joint joint="square_2_27_rz" coef="1" />
      <joint joint="square_1_27_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_28" stiffness="19235.0" springlength="0">
      <site site="square_1_28_v1" />
      <site site="square_2_28_v3" />
    </spatial>
    <fixed name="torsion_v_1_28" stiffness="0.0427" springlength="0">
      <joint joint="square_2_28_rz" coef="1" />
      <joint joint="square_1_28_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_29" stiffness="19235.0" springlength="0">
      <site site="square_1_29_v1" />
      <site site="square_2_29_v3" />
    </spatial>
    <fixed name="torsion_v_1_29" stiffness="0.0427" springlength="0">
      <joint joint="square_2_29_rz" coef="1" />
      <joint joint="square_1_29_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_30" stiffness="19235.0" springlength="0">
      <site site="square_1_30_v1" />
      <site site="square_2_30_v3" />
    </spatial>
    <fixed name="torsion_v_1_30" stiffness="0.0427" springlength="0">
      <joint joint="square_2_30_rz" coef="1" />
      <joint joint="square_1_30_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_31" stiffness="19235.0" springlength="0">
      <site site="square_1_31_v1" />
      <site site="square_2_31_v3" />
    </spatial>
    <fixed name="torsion_v_1_31" stiffness="0.0427" springlength="0">
      <joint joint="square_2_31_rz" coef="1" />
      <joint joint="square_1_31_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_32" stiffness="19235.0" springlength="0">
      <site site="square_1_32_v1" />
      <site site="square_2_32_v3" />
    </spatial>
    <fixed name="torsion_v_1_32" stiffness="0.0427" springlength="0">
      <joint joint="square_2_32_rz" coef="1" />
      <joint joint="square_1_32_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_33" stiffness="19235.0" springlength="0">
      <site site="square_1_33_v1" />
      <site site="square_2_33_v3" />
    </spatial>
    <fixed name="torsion_v_1_33" stiffness="0.0427" springlength="0">
      <joint joint="square_2_33_rz" coef="1" />
      <joint joint="square_1_33_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_34" stiffness="19235.0" springlength="0">
      <site site="square_1_34_v1" />
      <site site="square_2_34_v3" />
    </spatial>
    <fixed name="torsion_v_1_34" stiffness="0.0427" springlength="0">
      <joint joint="square_2_34_rz" coef="1" />
      <joint joint="square_1_34_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_35" stiffness="19235.0" springlength="0">
      <site site="square_1_35_v1" />
      <site site="square_2_35_v3" />
    </spatial>
    <fixed name="torsion_v_1_35" stiffness="0.0427" springlength="0">
      <joint joint="square_2_35_rz" coef="1" />
      <joint joint="square_1_35_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_36" stiffness="19235.0" springlength="0">
      <site site="square_1_36_v1" />
      <site site="square_2_36_v3" />
    </spatial>
    <fixed name="torsion_v_1_36" stiffness="0.0427" springlength="0">
      <joint joint="square_2_36_rz" coef="1" />
      <joint joint="square_1_36_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_37" stiffness="19235.0" springlength="0">
      <site site="square_1_37_v1" />
      <site site="square_2_37_v3" />
    </spatial>
    <fixed name="torsion_v_1_37" stiffness="0.0427" springlength="0">
      <joint joint="square_2_37_rz" coef="1" />
      <joint joint="square_1_37_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_38" stiffness="19235.0" springlength="0">
      <site site="square_1_38_v1" />
      <site site="square_2_38_v3" />
    </spatial>
    <fixed name="torsion_v_1_38" stiffness="0.0427" springlength="0">
      <joint joint="square_2_38_rz" coef="1" />
      <joint joint="square_1_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_1_39" stiffness="19235.0" springlength="0">
      <site site="square_1_39_v1" />
      <site site="square_2_39_v3" />
    </spatial>
    <spatial name="spring_v_2_0" stiffness="19235.0" springlength="0">
      <site site="square_2_0_v1" />
      <site site="square_3_0_v3" />
    </spatial>
    <spatial name="spring_v_2_1" stiffness="19235.0" springlength="0">
      <site site="square_2_1_v1" />
      <site site="square_3_1_v3" />
    </spatial>
    <fixed name="torsion_v_2_1" stiffness="0.0427" springlength="0">
      <joint joint="square_3_1_rz" coef="1" />
      <joint joint="square_2_1_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_2" stiffness="19235.0" springlength="0">
      <site site="square_2_2_v1" />
      <site site="square_3_2_v3" />
    </spatial>
    <fixed name="torsion_v_2_2" stiffness="0.0427" springlength="0">
      <joint joint="square_3_2_rz" coef="1" />
      <joint joint="square_2_2_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_3" stiffness="19235.0" springlength="0">
      <site site="square_2_3_v1" />
      <site site="square_3_3_v3" />
    </spatial>
    <fixed name="torsion_v_2_3" stiffness="0.0427" springlength="0">
      <joint joint="square_3_3_rz" coef="1" />
      <joint joint="square_2_3_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_4" stiffness="19235.0" springlength="0">
      <site site="square_2_4_v1" />
      <site site="square_3_4_v3" />
    </spatial>
    <fixed name="torsion_v_2_4" stiffness="0.0427" springlength="0">
      <joint joint="square_3_4_rz" coef="1" />
      <joint joint="square_2_4_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_5" stiffness="19235.0" springlength="0">
      <site site="square_2_5_v1" />
      <site site="square_3_5_v3" />
    </spatial>
    <fixed name="torsion_v_2_5" stiffness="0.0427" springlength="0">
      <joint joint="square_3_5_rz" coef="1" />
      <joint joint="square_2_5_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_6" stiffness="19235.0" springlength="0">
      <site site="square_2_6_v1" />
      <site site="square_3_6_v3" />
    </spatial>
    <fixed name="torsion_v_2_6" stiffness="0.0427" springlength="0">
      <joint joint="square_3_6_rz" coef="1" />
      <joint joint="square_2_6_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_7" stiffness="19235.0" springlength="0">
      <site site="square_2_7_v1" />
      <site site="square_3_7_v3" />
    </spatial>
    <fixed name="torsion_v_2_7" stiffness="0.0427" springlength="0">
      <joint joint="square_3_7_rz" coef="1" />
      <joint joint="square_2_7_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_8" stiffness="19235.0" springlength="0">
      <site site="square_2_8_v1" />
      <site site="square_3_8_v3" />
    </spatial>
    <fixed name="torsion_v_2_8" stiffness="0.0427" springlength="0">
      <joint joint="square_3_8_rz" coef="1" />
      <joint joint="square_2_8_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_9" stiffness="19235.0" springlength="0">
      <site site="square_2_9_v1" />
      <site site="square_3_9_v3" />
    </spatial>
    <fixed name="torsion_v_2_9" stiffness="0.0427" springlength="0">
      <joint joint="square_3_9_rz" coef="1" />
      <joint joint="square_2_9_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_10" stiffness="19235.0" springlength="0">
      <site site="square_2_10_v1" />
      <site site="square_3_10_v3" />
    </spatial>
    <fixed name="torsion_v_2_10" stiffness="0.0427" springlength="0">
      <joint joint="square_3_10_rz" coef="1" />
      <joint joint="square_2_10_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_11" stiffness="19235.0" springlength="0">
      <site site="square_2_11_v1" />
      <site site="square_3_11_v3" />
    </spatial>
    <fixed name="torsion_v_2_11" stiffness="0.0427" springlength="0">
      <joint joint="square_3_11_rz" coef="1" />
      <joint joint="square_2_11_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_12" stiffness="19235.0" springlength="0">
      <site site="square_2_12_v1" />
      <site site="square_3_12_v3" />
    </spatial>
    <fixed name="torsion_v_2_12" stiffness="0.0427" springlength="0">
      <joint joint="square_3_12_rz" coef="1" />
      <joint joint="square_2_12_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_13" stiffness="19235.0" springlength="0">
      <site site="square_2_13_v1" />
      <site site="square_3_13_v3" />
    </spatial>
    <fixed name="torsion_v_2_13" stiffness="0.0427" springlength="0">
      <joint joint="square_3_13_rz" coef="1" />
      <joint joint="square_2_13_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_14" stiffness="19235.0" springlength="0">
      <site site="square_2_14_v1" />
      <site site="square_3_14_v3" />
    </spatial>
    <fixed name="torsion_v_2_14" stiffness="0.0427" springlength="0">
      <joint joint="square_3_14_rz" coef="1" />
      <joint joint="square_2_14_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_15" stiffness="19235.0" springlength="0">
      <site site="square_2_15_v1" />
      <site site="square_3_15_v3" />
    </spatial>
    <fixed name="torsion_v_2_15" stiffness="0.0427" springlength="0">
      <joint joint="square_3_15_rz" coef="1" />
      <joint joint="square_2_15_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_16" stiffness="19235.0" springlength="0">
      <site site="square_2_16_v1" />
      <site site="square_3_16_v3" />
    </spatial>
    <fixed name="torsion_v_2_16" stiffness="0.0427" springlength="0">
      <joint joint="square_3_16_rz" coef="1" />
      <joint joint="square_2_16_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_17" stiffness="19235.0" springlength="0">
      <site site="square_2_17_v1" />
      <site site="square_3_17_v3" />
    </spatial>
    <fixed name="torsion_v_2_17" stiffness="0.0427" springlength="0">
      <joint joint="square_3_17_rz" coef="1" />
      <joint joint="square_2_17_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_18" stiffness="19235.0" springlength="0">
      <site site="square_2_18_v1" />
      <site site="square_3_18_v3" />
    </spatial>
    <fixed name="torsion_v_2_18" stiffness="0.0427" springlength="0">
      <joint joint="square_3_18_rz" coef="1" />
      <joint joint="square_2_18_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_19" stiffness="19235.0" springlength="0">
      <site site="square_2_19_v1" />
      <site site="square_3_19_v3" />
    </spatial>
    <fixed name="torsion_v_2_19" stiffness="0.0427" springlength="0">
      <joint joint="square_3_19_rz" coef="1" />
      <joint joint="square_2_19_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_20" stiffness="19235.0" springlength="0">
      <site site="square_2_20_v1" />
      <site site="square_3_20_v3" />
    </spatial>
    <fixed name="torsion_v_2_20" stiffness="0.0427" springlength="0">
      <joint joint="square_3_20_rz" coef="1" />
      <joint joint="square_2_20_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_21" stiffness="19235.0" springlength="0">
      <site site="square_2_21_v1" />
      <site site="square_3_21_v3" />
    </spatial>
    <fixed name="torsion_v_2_21" stiffness="0.0427" springlength="0">
      <joint joint="square_3_21_rz" coef="1" />
      <joint joint="square_2_21_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_22" stiffness="19235.0" springlength="0">
      <site site="square_2_22_v1" />
      <site site="square_3_22_v3" />
    </spatial>
    <fixed name="torsion_v_2_22" stiffness="0.0427" springlength="0">
      <joint joint="square_3_22_rz" coef="1" />
      <joint joint="square_2_22_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_23" stiffness="19235.0" springlength="0">
      <site site="square_2_23_v1" />
      <site site="square_3_23_v3" />
    </spatial>
    <fixed name="torsion_v_2_23" stiffness="0.0427" springlength="0">
      <joint joint="square_3_23_rz" coef="1" />
      <joint joint="square_2_23_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_24" stiffness="19235.0" springlength="0">
      <site site="square_2_24_v1" />
      <site site="square_3_24_v3" />
    </spatial>
    <fixed name="torsion_v_2_24" stiffness="0.0427" springlength="0">
      <joint joint="square_3_24_rz" coef="1" />
      <joint joint="square_2_24_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_25" stiffness="19235.0" springlength="0">
      <site site="square_2_25_v1" />
      <site site="square_3_25_v3" />
    </spatial>
    <fixed name="torsion_v_2_25" stiffness="0.0427" springlength="0">
      <joint joint="square_3_25_rz" coef="1" />
      <joint joint="square_2_25_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_26" stiffness="19235.0" springlength="0">
      <site site="square_2_26_v1" />
      <site site="square_3_26_v3" />
    </spatial>
    <fixed name="torsion_v_2_26" stiffness="0.0427" springlength="0">
      <joint joint="square_3_26_rz" coef="1" />
      <joint joint="square_2_26_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_27" stiffness="19235.0" springlength="0">
      <site site="square_2_27_v1" />
      <site site="square_3_27_v3" />
    </spatial>
    <fixed name="torsion_v_2_27" stiffness="0.0427" springlength="0">
      <joint joint="square_3_27_rz" coef="1" />
      <joint joint="square_2_27_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_28" stiffness="19235.0" springlength="0">
      <site site="square_2_28_v1" />
      <site site="square_3_28_v3" />
    </spatial>
    <fixed name="torsion_v_2_28" stiffness="0.0427" springlength="0">
      <joint joint="square_3_28_rz" coef="1" />
      <joint joint="square_2_28_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_29" stiffness="19235.0" springlength="0">
      <site site="square_2_29_v1" />
      <site site="square_3_29_v3" />
    </spatial>
    <fixed name="torsion_v_2_29" stiffness="0.0427" springlength="0">
      <joint joint="square_3_29_rz" coef="1" />
      <joint joint="square_2_29_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_30" stiffness="19235.0" springlength="0">
      <site site="square_2_30_v1" />
      <site site="square_3_30_v3" />
    </spatial>
    <fixed name="torsion_v_2_30" stiffness="0.0427" springlength="0">
      <joint joint="square_3_30_rz" coef="1" />
      <joint joint="square_2_30_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_31" stiffness="19235.0" springlength="0">
      <site site="square_2_31_v1" />
      <site site="square_3_31_v3" />
    </spatial>
    <fixed name="torsion_v_2_31" stiffness="0.0427" springlength="0">
      <joint joint="square_3_31_rz" coef="1" />
      <joint joint="square_2_31_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_32" stiffness="19235.0" springlength="0">
      <site site="square_2_32_v1" />
      <site site="square_3_32_v3" />
    </spatial>
    <fixed name="torsion_v_2_32" stiffness="0.0427" springlength="0">
      <joint joint="square_3_32_rz" coef="1" />
      <joint joint="square_2_32_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_33" stiffness="19235.0" springlength="0">
      <site site="square_2_33_v1" />
      <site site="square_3_33_v3" />
    </spatial>
    <fixed name="torsion_v_2_33" stiffness="0.0427" springlength="0">
      <joint joint="square_3_33_rz" coef="1" />
      <joint joint="square_2_33_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_34" stiffness="19235.0" springlength="0">
      <site site="square_2_34_v1" />
      <site site="square_3_34_v3" />
    </spatial>
    <fixed name="torsion_v_2_34" stiffness="0.0427" springlength="0">
      <joint joint="square_3_34_rz" coef="1" />
      <joint joint="square_2_34_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_35" stiffness="19235.0" springlength="0">
      <site site="square_2_35_v1" />
      <site site="square_3_35_v3" />
    </spatial>
    <fixed name="torsion_v_2_35" stiffness="0.0427" springlength="0">
      <joint joint="square_3_35_rz" coef="1" />
      <joint joint="square_2_35_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_36" stiffness="19235.0" springlength="0">
      <site site="square_2_36_v1" />
      <site site="square_3_36_v3" />
    </spatial>
    <fixed name="torsion_v_2_36" stiffness="0.0427" springlength="0">
      <joint joint="square_3_36_rz" coef="1" />
      <joint joint="square_2_36_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_37" stiffness="19235.0" springlength="0">
      <site site="square_2_37_v1" />
      <site site="square_3_37_v3" />
    </spatial>
    <fixed name="torsion_v_2_37" stiffness="0.0427" springlength="0">
      <joint joint="square_3_37_rz" coef="1" />
      <joint joint="square_2_37_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_38" stiffness="19235.0" springlength="0">
      <site site="square_2_38_v1" />
      <site site="square_3_38_v3" />
    </spatial>
    <fixed name="torsion_v_2_38" stiffness="0.0427" springlength="0">
      <joint joint="square_3_38_rz" coef="1" />
      <joint joint="square_2_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_2_39" stiffness="19235.0" springlength="0">
      <site site="square_2_39_v1" />
      <site site="square_3_39_v3" />
    </spatial>
    <spatial name="spring_v_3_0" stiffness="19235.0" springlength="0">
      <site site="square_3_0_v1" />
      <site site="square_4_0_v3" />
    </spatial>
    <spatial name="spring_v_3_1" stiffness="19235.0" springlength="0">
      <site site="square_3_1_v1" />
      <site site="square_4_1_v3" />
    </spatial>
    <fixed name="torsion_v_3_1" stiffness="0.0427" springlength="0">
      <joint joint="square_4_1_rz" coef="1" />
      <joint joint="square_3_1_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_2" stiffness="19235.0" springlength="0">
      <site site="square_3_2_v1" />
      <site site="square_4_2_v3" />
    </spatial>
    <fixed name="torsion_v_3_2" stiffness="0.0427" springlength="0">
      <joint joint="square_4_2_rz" coef="1" />
      <joint joint="square_3_2_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_3" stiffness="19235.0" springlength="0">
      <site site="square_3_3_v1" />
      <site site="square_4_3_v3" />
    </spatial>
    <fixed name="torsion_v_3_3" stiffness="0.0427" springlength="0">
      <joint joint="square_4_3_rz" coef="1" />
      <joint joint="square_3_3_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_4" stiffness="19235.0" springlength="0">
      <site site="square_3_4_v1" />
      <site site="square_4_4_v3" />
    </spatial>
    <fixed name="torsion_v_3_4" stiffness="0.0427" springlength="0">
      <joint joint="square_4_4_rz" coef="1" />
      <joint joint="square_3_4_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_5" stiffness="19235.0" springlength="0">
      <site site="square_3_5_v1" />
      <site site="square_4_5_v3" />
    </spatial>
    <fixed name="torsion_v_3_5" stiffness="0.0427" springlength="0">
      <joint joint="square_4_5_rz" coef="1" />
      <joint joint="square_3_5_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_6" stiffness="19235.0" springlength="0">
      <site site="square_3_6_v1" />
      <site site="square_4_6_v3" />
    </spatial>
    <fixed name="torsion_v_3_6" stiffness="0.0427" springlength="0">
      <joint joint="square_4_6_rz" coef="1" />
      <joint joint="square_3_6_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_7" stiffness="19235.0" springlength="0">
      <site site="square_3_7_v1" />
      <site site="square_4_7_v3" />
    </spatial>
    <fixed name="torsion_v_3_7" stiffness="0.0427" springlength="0">
      <joint joint="square_4_7_rz" coef="1" />
      <joint joint="square_3_7_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_8" stiffness="19235.0" springlength="0">
      <site site="square_3_8_v1" />
      <site site="square_4_8_v3" />
    </spatial>
    <fixed name="torsion_v_3_8" stiffness="0.0427" springlength="0">
      <joint joint="square_4_8_rz" coef="1" />
      <joint joint="square_3_8_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_9" stiffness="19235.0" springlength="0">
      <site site="square_3_9_v1" />
      <site site="square_4_9_v3" />
    </spatial>
    <fixed name="torsion_v_3_9" stiffness="0.0427" springlength="0">
      <joint joint="square_4_9_rz" coef="1" />
      <joint joint="square_3_9_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_10" stiffness="19235.0" springlength="0">
      <site site="square_3_10_v1" />
      <site site="square_4_10_v3" />
    </spatial>
    <fixed name="torsion_v_3_10" stiffness="0.0427" springlength="0">
      <joint joint="square_4_10_rz" coef="1" />
      <joint joint="square_3_10_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_11" stiffness="19235.0" springlength="0">
      <site site="square_3_11_v1" />
      <site site="square_4_11_v3" />
    </spatial>
    <fixed name="torsion_v_3_11" stiffness="0.0427" springlength="0">
      <joint joint="square_4_11_rz" coef="1" />
      <joint joint="square_3_11_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_12" stiffness="19235.0" springlength="0">
      <site site="square_3_12_v1" />
      <site site="square_4_12_v3" />
    </spatial>
    <fixed name="torsion_v_3_12" stiffness="0.0427" springlength="0">
      <joint joint="square_4_12_rz" coef="1" />
      <joint joint="square_3_12_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_13" stiffness="19235.0" springlength="0">
      <site site="square_3_13_v1" />
      <site site="square_4_13_v3" />
    </spatial>
    <fixed name="torsion_v_3_13" stiffness="0.0427" springlength="0">
      <joint joint="square_4_13_rz" coef="1" />
      <joint joint="square_3_13_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_14" stiffness="19235.0" springlength="0">
      <site site="square_3_14_v1" />
      <site site="square_4_14_v3" />
    </spatial>
    <fixed name="torsion_v_3_14" stiffness="0.0427" springlength="0">
      <joint joint="square_4_14_rz" coef="1" />
      <joint joint="square_3_14_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_15" stiffness="19235.0" springlength="0">
      <site site="square_3_15_v1" />
      <site site="square_4_15_v3" />
    </spatial>
    <fixed name="torsion_v_3_15" stiffness="0.0427" springlength="0">
      <joint joint="square_4_15_rz" coef="1" />
      <joint joint="square_3_15_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_16" stiffness="19235.0" springlength="0">
      <site site="square_3_16_v1" />
      <site site="square_4_16_v3" />
    </spatial>
    <fixed name="torsion_v_3_16" stiffness="0.0427" springlength="0">
      <joint joint="square_4_16_rz" coef="1" />
      <joint joint="square_3_16_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_17" stiffness="19235.0" springlength="0">
      <site site="square_3_17_v1" />
      <site site="square_4_17_v3" />
    </spatial>
    <fixed name="torsion_v_3_17" stiffness="0.0427" springlength="0">
      <joint joint="square_4_17_rz" coef="1" />
      <joint joint="square_3_17_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_18" stiffness="19235.0" springlength="0">
      <site site="square_3_18_v1" />
      <site site="square_4_18_v3" />
    </spatial>
    <fixed name="torsion_v_3_18" stiffness="0.0427" springlength="0">
      <joint joint="square_4_18_rz" coef="1" />
      <joint joint="square_3_18_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_19" stiffness="19235.0" springlength="0">
      <site site="square_3_19_v1" />
      <site site="square_4_19_v3" />
    </spatial>
    <fixed name="torsion_v_3_19" stiffness="0.0427" springlength="0">
      <joint joint="square_4_19_rz" coef="1" />
      <joint joint="square_3_19_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_20" stiffness="19235.0" springlength="0">
      <site site="square_3_20_v1" />
      <site site="square_4_20_v3" />
    </spatial>
    <fixed name="torsion_v_3_20" stiffness="0.0427" springlength="0">
      <joint joint="square_4_20_rz" coef="1" />
      <joint joint="square_3_20_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_21" stiffness="19235.0" springlength="0">
      <site site="square_3_21_v1" />
      <site site="square_4_21_v3" />
    </spatial>
    <fixed name="torsion_v_3_21" stiffness="0.0427" springlength="0">
      <joint joint="square_4_21_rz" coef="1" />
      <joint joint="square_3_21_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_22" stiffness="19235.0" springlength="0">
      <site site="square_3_22_v1" />
      <site site="square_4_22_v3" />
    </spatial>
    <fixed name="torsion_v_3_22" stiffness="0.0427" springlength="0">
      <joint joint="square_4_22_rz" coef="1" />
      <joint joint="square_3_22_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_23" stiffness="19235.0" springlength="0">
      <site site="square_3_23_v1" />
      <site site="square_4_23_v3" />
    </spatial>
    <fixed name="torsion_v_3_23" stiffness="0.0427" springlength="0">
      <joint joint="square_4_23_rz" coef="1" />
      <joint joint="square_3_23_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_24" stiffness="19235.0" springlength="0">
      <site site="square_3_24_v1" />
      <site site="square_4_24_v3" />
    </spatial>
    <fixed name="torsion_v_3_24" stiffness="0.0427" springlength="0">
      <joint joint="square_4_24_rz" coef="1" />
      <joint joint="square_3_24_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_25" stiffness="19235.0" springlength="0">
      <site site="square_3_25_v1" />
      <site site="square_4_25_v3" />
    </spatial>
    <fixed name="torsion_v_3_25" stiffness="0.0427" springlength="0">
      <joint joint="square_4_25_rz" coef="1" />
      <joint joint="square_3_25_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_26" stiffness="19235.0" springlength="0">
      <site site="square_3_26_v1" />
      <site site="square_4_26_v3" />
    </spatial>
    <fixed name="torsion_v_3_26" stiffness="0.0427" springlength="0">
      <joint joint="square_4_26_rz" coef="1" />
      <joint joint="square_3_26_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_27" stiffness="19235.0" springlength="0">
      <site site="square_3_27_v1" />
      <site site="square_4_27_v3" />
    </spatial>
    <fixed name="torsion_v_3_27" stiffness="0.0427" springlength="0">
      <joint joint="square_4_27_rz" coef="1" />
      <joint joint="square_3_27_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_28" stiffness="19235.0" springlength="0">
      <site site="square_3_28_v1" />
      <site site="square_4_28_v3" />
    </spatial>
    <fixed name="torsion_v_3_28" stiffness="0.0427" springlength="0">
      <joint joint="square_4_28_rz" coef="1" />
      <joint joint="square_3_28_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_29" stiffness="19235.0" springlength="0">
      <site site="square_3_29_v1" />
      <site site="square_4_29_v3" />
    </spatial>
    <fixed name="torsion_v_3_29" stiffness="0.0427" springlength="0">
      <joint joint="square_4_29_rz" coef="1" />
      <joint joint="square_3_29_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_30" stiffness="19235.0" springlength="0">
      <site site="square_3_30_v1" />
      <site site="square_4_30_v3" />
    </spatial>
    <fixed name="torsion_v_3_30" stiffness="0.0427" springlength="0">
      <joint joint="square_4_30_rz" coef="1" />
      <joint joint="square_3_30_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_31" stiffness="19235.0" springlength="0">
      <site site="square_3_31_v1" />
      <site site="square_4_31_v3" />
    </spatial>
    <fixed name="torsion_v_3_31" stiffness="0.0427" springlength="0">
      <joint joint="square_4_31_rz" coef="1" />
      <joint joint="square_3_31_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_32" stiffness="19235.0" springlength="0">
      <site site="square_3_32_v1" />
      <site site="square_4_32_v3" />
    </spatial>
    <fixed name="torsion_v_3_32" stiffness="0.0427" springlength="0">
      <joint joint="square_4_32_rz" coef="1" />
      <joint joint="square_3_32_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_33" stiffness="19235.0" springlength="0">
      <site site="square_3_33_v1" />
      <site site="square_4_33_v3" />
    </spatial>
    <fixed name="torsion_v_3_33" stiffness="0.0427" springlength="0">
      <joint joint="square_4_33_rz" coef="1" />
      <joint joint="square_3_33_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_34" stiffness="19235.0" springlength="0">
      <site site="square_3_34_v1" />
      <site site="square_4_34_v3" />
    </spatial>
    <fixed name="torsion_v_3_34" stiffness="0.0427" springlength="0">
      <joint joint="square_4_34_rz" coef="1" />
      <joint joint="square_3_34_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_35" stiffness="19235.0" springlength="0">
      <site site="square_3_35_v1" />
      <site site="square_4_35_v3" />
    </spatial>
    <fixed name="torsion_v_3_35" stiffness="0.0427" springlength="0">
      <joint joint="square_4_35_rz" coef="1" />
      <joint joint="square_3_35_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_36" stiffness="19235.0" springlength="0">
      <site site="square_3_36_v1" />
      <site site="square_4_36_v3" />
    </spatial>
    <fixed name="torsion_v_3_36" stiffness="0.0427" springlength="0">
      <joint joint="square_4_36_rz" coef="1" />
      <joint joint="square_3_36_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_37" stiffness="19235.0" springlength="0">
      <site site="square_3_37_v1" />
      <site site="square_4_37_v3" />
    </spatial>
    <fixed name="torsion_v_3_37" stiffness="0.0427" springlength="0">
      <joint joint="square_4_37_rz" coef="1" />
      <joint joint="square_3_37_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_38" stiffness="19235.0" springlength="0">
      <site site="square_3_38_v1" />
      <site site="square_4_38_v3" />
    </spatial>
    <fixed name="torsion_v_3_38" stiffness="0.0427" springlength="0">
      <joint joint="square_4_38_rz" coef="1" />
      <joint joint="square_3_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_3_39" stiffness="19235.0" springlength="0">
      <site site="square_3_39_v1" />
      <site site="square_4_39_v3" />
    </spatial>
    <spatial name="spring_v_4_0" stiffness="19235.0" springlength="0">
      <site site="square_4_0_v1" />
      <site site="square_5_0_v3" />
    </spatial>
    <spatial name="spring_v_4_1" stiffness="19235.0" springlength="0">
      <site site="square_4_1_v1" />
      <site site="square_5_1_v3" />
    </spatial>
    <fixed name="torsion_v_4_1" stiffness="0.0427" springlength="0">
      <joint joint="square_5_1_rz" coef="1" />
      <joint joint="square_4_1_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_2" stiffness="19235.0" springlength="0">
      <site site="square_4_2_v1" />
      <site site="square_5_2_v3" />
    </spatial>
    <fixed name="torsion_v_4_2" stiffness="0.0427" springlength="0">
      <joint joint="square_5_2_rz" coef="1" />
      <joint joint="square_4_2_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_3" stiffness="19235.0" springlength="0">
      <site site="square_4_3_v1" />
      <site site="square_5_3_v3" />
    </spatial>
    <fixed name="torsion_v_4_3" stiffness="0.0427" springlength="0">
      <joint joint="square_5_3_rz" coef="1" />
      <joint joint="square_4_3_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_4" stiffness="19235.0" springlength="0">
      <site site="square_4_4_v1" />
      <site site="square_5_4_v3" />
    </spatial>
    <fixed name="torsion_v_4_4" stiffness="0.0427" springlength="0">
      <joint joint="square_5_4_rz" coef="1" />
      <joint joint="square_4_4_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_5" stiffness="19235.0" springlength="0">
      <site site="square_4_5_v1" />
      <site site="square_5_5_v3" />
    </spatial>
    <fixed name="torsion_v_4_5" stiffness="0.0427" springlength="0">
      <joint joint="square_5_5_rz" coef="1" />
      <joint joint="square_4_5_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_6" stiffness="19235.0" springlength="0">
      <site site="square_4_6_v1" />
      <site site="square_5_6_v3" />
    </spatial>
    <fixed name="torsion_v_4_6" stiffness="0.0427" springlength="0">
      <joint joint="square_5_6_rz" coef="1" />
      <joint joint="square_4_6_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_7" stiffness="19235.0" springlength="0">
      <site site="square_4_7_v1" />
      <site site="square_5_7_v3" />
    </spatial>
    <fixed name="torsion_v_4_7" stiffness="0.0427" springlength="0">
      <joint joint="square_5_7_rz" coef="1" />
      <joint joint="square_4_7_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_8" stiffness="19235.0" springlength="0">
      <site site="square_4_8_v1" />
      <site site="square_5_8_v3" />
    </spatial>
    <fixed name="torsion_v_4_8" stiffness="0.0427" springlength="0">
      <joint joint="square_5_8_rz" coef="1" />
      <joint joint="square_4_8_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_9" stiffness="19235.0" springlength="0">
      <site site="square_4_9_v1" />
      <site site="square_5_9_v3" />
    </spatial>
    <fixed name="torsion_v_4_9" stiffness="0.0427" springlength="0">
      <joint joint="square_5_9_rz" coef="1" />
      <joint joint="square_4_9_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_10" stiffness="19235.0" springlength="0">
      <site site="square_4_10_v1" />
      <site site="square_5_10_v3" />
    </spatial>
    <fixed name="torsion_v_4_10" stiffness="0.0427" springlength="0">
      <joint joint="square_5_10_rz" coef="1" />
      <joint joint="square_4_10_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_11" stiffness="19235.0" springlength="0">
      <site site="square_4_11_v1" />
      <site site="square_5_11_v3" />
    </spatial>
    <fixed name="torsion_v_4_11" stiffness="0.0427" springlength="0">
      <joint joint="square_5_11_rz" coef="1" />
      <joint joint="square_4_11_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_12" stiffness="19235.0" springlength="0">
      <site site="square_4_12_v1" />
      <site site="square_5_12_v3" />
    </spatial>
    <fixed name="torsion_v_4_12" stiffness="0.0427" springlength="0">
      <joint joint="square_5_12_rz" coef="1" />
      <joint joint="square_4_12_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_13" stiffness="19235.0" springlength="0">
      <site site="square_4_13_v1" />
      <site site="square_5_13_v3" />
    </spatial>
    <fixed name="torsion_v_4_13" stiffness="0.0427" springlength="0">
      <joint joint="square_5_13_rz" coef="1" />
      <joint joint="square_4_13_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_14" stiffness="19235.0" springlength="0">
      <site site="square_4_14_v1" />
      <site site="square_5_14_v3" />
    </spatial>
    <fixed name="torsion_v_4_14" stiffness="0.0427" springlength="0">
      <joint joint="square_5_14_rz" coef="1" />
      <joint joint="square_4_14_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_15" stiffness="19235.0" springlength="0">
      <site site="square_4_15_v1" />
      <site site="square_5_15_v3" />
    </spatial>
    <fixed name="torsion_v_4_15" stiffness="0.0427" springlength="0">
      <joint joint="square_5_15_rz" coef="1" />
      <joint joint="square_4_15_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_16" stiffness="19235.0" springlength="0">
      <site site="square_4_16_v1" />
      <site site="square_5_16_v3" />
    </spatial>
    <fixed name="torsion_v_4_16" stiffness="0.0427" springlength="0">
      <joint joint="square_5_16_rz" coef="1" />
      <joint joint="square_4_16_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_17" stiffness="19235.0" springlength="0">
      <site site="square_4_17_v1" />
      <site site="square_5_17_v3" />
    </spatial>
    <fixed name="torsion_v_4_17" stiffness="0.0427" springlength="0">
      <joint joint="square_5_17_rz" coef="1" />
      <joint joint="square_4_17_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_18" stiffness="19235.0" springlength="0">
      <site site="square_4_18_v1" />
      <site site="square_5_18_v3" />
    </spatial>
    <fixed name="torsion_v_4_18" stiffness="0.0427" springlength="0">
      <joint joint="square_5_18_rz" coef="1" />
      <joint joint="square_4_18_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_19" stiffness="19235.0" springlength="0">
      <site site="square_4_19_v1" />
      <site site="square_5_19_v3" />
    </spatial>
    <fixed name="torsion_v_4_19" stiffness="0.0427" springlength="0">
      <joint joint="square_5_19_rz" coef="1" />
      <joint joint="square_4_19_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_20" stiffness="19235.0" springlength="0">
      <site site="square_4_20_v1" />
      <site site="square_5_20_v3" />
    </spatial>
    <fixed name="torsion_v_4_20" stiffness="0.0427" springlength="0">
      <joint joint="square_5_20_rz" coef="1" />
      <joint joint="square_4_20_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_21" stiffness="19235.0" springlength="0">
      <site site="square_4_21_v1" />
      <site site="square_5_21_v3" />
    </spatial>
    <fixed name="torsion_v_4_21" stiffness="0.0427" springlength="0">
      <joint joint="square_5_21_rz" coef="1" />
      <joint joint="square_4_21_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_22" stiffness="19235.0" springlength="0">
      <site site="square_4_22_v1" />
      <site site="square_5_22_v3" />
    </spatial>
    <fixed name="torsion_v_4_22" stiffness="0.0427" springlength="0">
      <joint joint="square_5_22_rz" coef="1" />
      <joint joint="square_4_22_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_23" stiffness="19235.0" springlength="0">
      <site site="square_4_23_v1" />
      <site site="square_5_23_v3" />
    </spatial>
    <fixed name="torsion_v_4_23" stiffness="0.0427" springlength="0">
      <joint joint="square_5_23_rz" coef="1" />
      <joint joint="square_4_23_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_24" stiffness="19235.0" springlength="0">
      <site site="square_4_24_v1" />
      <site site="square_5_24_v3" />
    </spatial>
    <fixed name="torsion_v_4_24" stiffness="0.0427" springlength="0">
      <joint joint="square_5_24_rz" coef="1" />
      <joint joint="square_4_24_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_25" stiffness="19235.0" springlength="0">
      <site site="square_4_25_v1" />
      <site site="square_5_25_v3" />
    </spatial>
    <fixed name="torsion_v_4_25" stiffness="0.0427" springlength="0">
      <joint joint="square_5_25_rz" coef="1" />
      <joint joint="square_4_25_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_26" stiffness="19235.0" springlength="0">
      <site site="square_4_26_v1" />
      <site site="square_5_26_v3" />
    </spatial>
    <fixed name="torsion_v_4_26" stiffness="0.0427" springlength="0">
      <joint joint="square_5_26_rz" coef="1" />
      <joint joint="square_4_26_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_27" stiffness="19235.0" springlength="0">
      <site site="square_4_27_v1" />
      <site site="square_5_27_v3" />
    </spatial>
    <fixed name="torsion_v_4_27" stiffness="0.0427" springlength="0">
      <joint joint="square_5_27_rz" coef="1" />
      <joint joint="square_4_27_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_28" stiffness="19235.0" springlength="0">
      <site site="square_4_28_v1" />
      <site site="square_5_28_v3" />
    </spatial>
    <fixed name="torsion_v_4_28" stiffness="0.0427" springlength="0">
      <joint joint="square_5_28_rz" coef="1" />
      <joint joint="square_4_28_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_29" stiffness="19235.0" springlength="0">
      <site site="square_4_29_v1" />
      <site site="square_5_29_v3" />
    </spatial>
    <fixed name="torsion_v_4_29" stiffness="0.0427" springlength="0">
      <joint joint="square_5_29_rz" coef="1" />
      <joint joint="square_4_29_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_30" stiffness="19235.0" springlength="0">
      <site site="square_4_30_v1" />
      <site site="square_5_30_v3" />
    </spatial>
    <fixed name="torsion_v_4_30" stiffness="0.0427" springlength="0">
      <joint joint="square_5_30_rz" coef="1" />
      <joint joint="square_4_30_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_31" stiffness="19235.0" springlength="0">
      <site site="square_4_31_v1" />
      <site site="square_5_31_v3" />
    </spatial>
    <fixed name="torsion_v_4_31" stiffness="0.0427" springlength="0">
      <joint joint="square_5_31_rz" coef="1" />
      <joint joint="square_4_31_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_32" stiffness="19235.0" springlength="0">
      <site site="square_4_32_v1" />
      <site site="square_5_32_v3" />
    </spatial>
    <fixed name="torsion_v_4_32" stiffness="0.0427" springlength="0">
      <joint joint="square_5_32_rz" coef="1" />
      <joint joint="square_4_32_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_33" stiffness="19235.0" springlength="0">
      <site site="square_4_33_v1" />
      <site site="square_5_33_v3" />
    </spatial>
    <fixed name="torsion_v_4_33" stiffness="0.0427" springlength="0">
      <joint joint="square_5_33_rz" coef="1" />
      <joint joint="square_4_33_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_34" stiffness="19235.0" springlength="0">
      <site site="square_4_34_v1" />
      <site site="square_5_34_v3" />
    </spatial>
    <fixed name="torsion_v_4_34" stiffness="0.0427" springlength="0">
      <joint joint="square_5_34_rz" coef="1" />
      <joint joint="square_4_34_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_35" stiffness="19235.0" springlength="0">
      <site site="square_4_35_v1" />
      <site site="square_5_35_v3" />
    </spatial>
    <fixed name="torsion_v_4_35" stiffness="0.0427" springlength="0">
      <joint joint="square_5_35_rz" coef="1" />
      <joint joint="square_4_35_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_36" stiffness="19235.0" springlength="0">
      <site site="square_4_36_v1" />
      <site site="square_5_36_v3" />
    </spatial>
    <fixed name="torsion_v_4_36" stiffness="0.0427" springlength="0">
      <joint joint="square_5_36_rz" coef="1" />
      <joint joint="square_4_36_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_37" stiffness="19235.0" springlength="0">
      <site site="square_4_37_v1" />
      <site site="square_5_37_v3" />
    </spatial>
    <fixed name="torsion_v_4_37" stiffness="0.0427" springlength="0">
      <joint joint="square_5_37_rz" coef="1" />
      <joint joint="square_4_37_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_38" stiffness="19235.0" springlength="0">
      <site site="square_4_38_v1" />
      <site site="square_5_38_v3" />
    </spatial>
    <fixed name="torsion_v_4_38" stiffness="0.0427" springlength="0">
      <joint joint="square_5_38_rz" coef="1" />
      <joint joint="square_4_38_rz" coef="-1" />
    </fixed>
    <spatial name="spring_v_4_39" stiffness="19235.0" springlength="0">
      <site site="square_4_39_v1" />
      <site site="square_5_39_v3" />
    </spatial>
  </tendon>
</mujoco>
