<!-- MuJoCo 2.2.2 twin of chitin::makeHexapod() (runtime/src/sample_models.cpp).
     Used by bench/mujoco/mujoco_compare_bench.cpp; see docs/performance.md,
     "chitin runtime vs MuJoCo 2.2.2", for the mapping and its limits.

     Frames: every MuJoCo body frame is the chitin link frame at joint value 0
     (coxa = mount RotZ(+-90 deg) at the hip; femur = RotX(90 deg) TransX(0.03);
     tibia = TransX(0.06)), so every hinge turns about its local z, as the DH
     convention does. Joints are declared in chitin's dof order, so qpos/qvel
     of both engines share one layout (free base p, quat wxyz, then lf..rh x
     coxa/femur/tibia). Joint values here are 0; the bench writes chitin's
     qpos0 (standing pose, base at z = 0.068953 m) before running.

     Masses/inertias: explicit <inertial> copied from sample_models.cpp (rods of
     radius 5 mm, 1 kg box base 0.3 x 0.15 x 0.05 m); no geom contributes mass.
     Only the foot spheres and the ground collide (contype/conaffinity), which
     is what chitin's sphere-vs-terrain contact does.

     Contact: chitin uses a penalty spring (k = 5e3 N/m, c = 5 N s/m per foot,
     mu_s 0.9 / mu_d 0.7, tangential anchor spring). MuJoCo has soft
     constraints instead; solref = (timeconst, dampratio) is chosen so that the
     constraint-space oscillator has the natural frequency and damping ratio of
     chitin's whole-body vertical mode on six feet:
       omega = sqrt(6 k / M) = 142 rad/s, zeta = 6 c / (2 sqrt(6 k M)) = 0.071,
       M = 1.48 kg; MuJoCo: k' = 1/(tc dr)^2, b' = 2/tc  =>  tc = 1/(omega zeta) = 0.0987 s, dr = 0.071.
     solimp stays at MuJoCo's default, so the static sink is not the same
     (MuJoCo's impedance makes it stiffer at rest); one friction coefficient
     (0.9 = chitin's static one), pyramidal cone, condim 3. -->
<mujoco model="chitin_hexapod">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <default>
    <joint type="hinge" axis="0 0 1" limited="false" damping="0.01" armature="0" frictionloss="0"/>
    <geom contype="0" conaffinity="0" condim="3" friction="0.9 0.005 0.0001" solref="0.0987 0.071"/>
    <default class="foot">
      <geom type="sphere" size="0.01" contype="1" conaffinity="0"/>
    </default>
  </default>
  <worldbody>
    <geom name="ground" type="plane" size="0 0 1" contype="0" conaffinity="1"/>
    <body name="hexapod" pos="0 0 0.068953">
      <freejoint name="hexapod"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.0020833333333333333 0.0077083333333333333 0.009375"/>
      <body name="lf_coxa" pos="0.1 0.075 0" quat="0.7071067811865476 0 0 0.7071067811865476">
        <joint name="lf_coxa"/>
        <inertial pos="0.015 0 0" mass="0.02" diaginertia="2.5e-7 1.625e-6 1.625e-6"/>
        <body name="lf_femur" pos="0.03 0 0" quat="0.7071067811865476 0.7071067811865476 0 0">
          <joint name="lf_femur"/>
          <inertial pos="0.03 0 0" mass="0.03" diaginertia="3.75e-7 9.1875e-6 9.1875e-6"/>
          <body name="lf_tibia" pos="0.06 0 0">
            <joint name="lf_tibia"/>
            <inertial pos="0.04 0 0" mass="0.03" diaginertia="3.75e-7 1.61875e-5 1.61875e-5"/>
            <geom name="lf_foot" class="foot" pos="0.08 0 0"/>
          </body>
        </body>
      </body>
      <body name="lm_coxa" pos="0 0.075 0" quat="0.7071067811865476 0 0 0.7071067811865476">
        <joint name="lm_coxa"/>
        <inertial pos="0.015 0 0" mass="0.02" diaginertia="2.5e-7 1.625e-6 1.625e-6"/>
        <body name="lm_femur" pos="0.03 0 0" quat="0.7071067811865476 0.7071067811865476 0 0">
          <joint name="lm_femur"/>
          <inertial pos="0.03 0 0" mass="0.03" diaginertia="3.75e-7 9.1875e-6 9.1875e-6"/>
          <body name="lm_tibia" pos="0.06 0 0">
            <joint name="lm_tibia"/>
            <inertial pos="0.04 0 0" mass="0.03" diaginertia="3.75e-7 1.61875e-5 1.61875e-5"/>
            <geom name="lm_foot" class="foot" pos="0.08 0 0"/>
          </body>
        </body>
      </body>
      <body name="lh_coxa" pos="-0.1 0.075 0" quat="0.7071067811865476 0 0 0.7071067811865476">
        <joint name="lh_coxa"/>
        <inertial pos="0.015 0 0" mass="0.02" diaginertia="2.5e-7 1.625e-6 1.625e-6"/>
        <body name="lh_femur" pos="0.03 0 0" quat="0.7071067811865476 0.7071067811865476 0 0">
          <joint name="lh_femur"/>
          <inertial pos="0.03 0 0" mass="0.03" diaginertia="3.75e-7 9.1875e-6 9.1875e-6"/>
          <body name="lh_tibia" pos="0.06 0 0">
            <joint name="lh_tibia"/>
            <inertial pos="0.04 0 0" mass="0.03" diaginertia="3.75e-7 1.61875e-5 1.61875e-5"/>
            <geom name="lh_foot" class="foot" pos="0.08 0 0"/>
          </body>
        </body>
      </body>
      <body name="rf_coxa" pos="0.1 -0.075 0" quat="0.7071067811865476 0 0 -0.7071067811865476">
        <joint name="rf_coxa"/>
        <inertial pos="0.015 0 0" mass="0.02" diaginertia="2.5e-7 1.625e-6 1.625e-6"/>
        <body name="rf_femur" pos="0.03 0 0" quat="0.7071067811865476 0.7071067811865476 0 0">
          <joint name="rf_femur"/>
          <inertial pos="0.03 0 0" mass="0.03" diaginertia="3.75e-7 9.1875e-6 9.1875e-6"/>
          <body name="rf_tibia" pos="0.06 0 0">
            <joint name="rf_tibia"/>
            <inertial pos="0.04 0 0" mass="0.03" diaginertia="3.75e-7 1.61875e-5 1.61875e-5"/>
            <geom name="rf_foot" class="foot" pos="0.08 0 0"/>
          </body>
        </body>
      </body>
      <body name="rm_coxa" pos="0 -0.075 0" quat="0.7071067811865476 0 0 -0.7071067811865476">
        <joint name="rm_coxa"/>
        <inertial pos="0.015 0 0" mass="0.02" diaginertia="2.5e-7 1.625e-6 1.625e-6"/>
        <body name="rm_femur" pos="0.03 0 0" quat="0.7071067811865476 0.7071067811865476 0 0">
          <joint name="rm_femur"/>
          <inertial pos="0.03 0 0" mass="0.03" diaginertia="3.75e-7 9.1875e-6 9.1875e-6"/>
          <body name="rm_tibia" pos="0.06 0 0">
            <joint name="rm_tibia"/>
            <inertial pos="0.04 0 0" mass="0.03" diaginertia="3.75e-7 1.61875e-5 1.61875e-5"/>
            <geom name="rm_foot" class="foot" pos="0.08 0 0"/>
          </body>
        </body>
      </body>
      <body name="rh_coxa" pos="-0.1 -0.075 0" quat="0.7071067811865476 0 0 -0.7071067811865476">
        <joint name="rh_coxa"/>
        <inertial pos="0.015 0 0" mass="0.02" diaginertia="2.5e-7 1.625e-6 1.625e-6"/>
        <body name="rh_femur" pos="0.03 0 0" quat="0.7071067811865476 0.7071067811865476 0 0">
          <joint name="rh_femur"/>
          <inertial pos="0.03 0 0" mass="0.03" diaginertia="3.75e-7 9.1875e-6 9.1875e-6"/>
          <body name="rh_tibia" pos="0.06 0 0">
            <joint name="rh_tibia"/>
            <inertial pos="0.04 0 0" mass="0.03" diaginertia="3.75e-7 1.61875e-5 1.61875e-5"/>
            <geom name="rh_foot" class="foot" pos="0.08 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
