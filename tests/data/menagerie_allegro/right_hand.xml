<mujoco model="allegro_right">
  <compiler angle="radian" meshdir="assets" autolimits="true" />
  <default>
    <default class="allegro_right">
      <joint axis="0 1 0" damping="1" />
      <position kp="10" />
      <geom density="800" />
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2" material="black" />
        <default class="palm_visual">
          <geom />
        </default>
        <default class="base_visual">
          <geom />
        </default>
        <default class="proximal_visual">
          <geom />
        </default>
        <default class="medial_visual">
          <geom />
        </default>
        <default class="distal_visual">
          <geom />
        </default>
        <default class="fingertip_visual">
          <geom pos="0 0 0.0267" material="white" />
        </default>
        <default class="thumbtip_visual">
          <geom pos="0 0 0.0423" material="white" />
        </default>
      </default>
      <default class="collision">
        <geom group="3" type="box" mass="0" />
        <default class="palm_collision">
          <geom size="0.0204 0.0565 0.0475" pos="-0.0093 0 -0.0475" />
        </default>
        <default class="base_collision">
          <geom size="0.0098 0.01375 0.0082" pos="0 0 0.0082" />
          <default class="thumb_base_collision">
            <geom size="0.0179 0.017 0.02275" pos="-0.0179 0.009 0.0145" />
          </default>
        </default>
        <default class="proximal_collision">
          <geom size="0.0098 0.01375 0.027" pos="0 0 0.027" />
          <default class="thumb_proximal_collision">
            <geom size="0.0098 0.01375 0.00885" pos="0 0 0.00885" />
          </default>
        </default>
        <default class="medial_collision">
          <geom size="0.0098 0.01375 0.0192" pos="0 0 0.0192" />
          <default class="thumb_medial_collision">
            <geom size="0.0098 0.01375 0.0257" pos="0 0 0.0257" />
          </default>
        </default>
        <default class="distal_collision">
          <geom size="0.0098 0.01375 0.008" pos="0 0 0.008" />
          <default class="thumb_distal_collision">
            <geom size="0.0098 0.01375 0.0157" pos="0 0 0.0157" />
          </default>
        </default>
        <default class="fingertip_collision">
          <geom type="capsule" size="0.012 0.01" pos="0 0 0.019" />
          <default class="thumbtip_collision">
            <geom type="capsule" size="0.012 0.008" pos="0 0 0.035" />
          </default>
        </default>
      </default>
      <default class="base">
        <joint axis="0 0 1" range="-0.47 0.47" />
        <position ctrlrange="-0.47 0.47" />
      </default>
      <default class="proximal">
        <joint range="-0.196 1.61" />
        <position ctrlrange="-0.196 1.61" />
      </default>
      <default class="medial">
        <joint range="-0.174 1.709" />
        <position ctrlrange="-0.174 1.709" />
      </default>
      <default class="distal">
        <joint range="-0.227 1.618" />
        <position ctrlrange="-0.227 1.618" />
      </default>
      <default class="thumb_base">
        <joint axis="-1 0 0" range="0.263 1.396" />
        <position ctrlrange="0.263 1.396" />
      </default>
      <default class="thumb_proximal">
        <joint axis="0 0 1" range="-0.105 1.163" />
        <position ctrlrange="-0.105 1.163" />
      </default>
      <default class="thumb_medial">
        <joint range="-0.189 1.644" />
        <position ctrlrange="-0.189 1.644" />
      </default>
      <default class="thumb_distal">
        <joint range="-0.162 1.719" />
        <position ctrlrange="-0.162 1.719" />
      </default>
    </default>
  </default>
  <asset>
    <material name="black" rgba="0.2 0.2 0.2 1" />
    <material name="white" rgba="0.9 0.9 0.9 1" />
  </asset>
  <worldbody>
    <body name="palm" quat="0 1 0 1" childclass="allegro_right">
      <inertial pos="-0.008985614689736786 -0.0039570973577419885 -0.04026927240767503" quat="0.47179778193865957 0.8816921624463154 0.00304806944757501 -0.004061146530907048" mass="0.3513564509550449" diaginertia="0.00044769667487645136 0.00030067114890379925 0.0002435451760350981" />
      <!-- <inertial mass="0.4154" pos="0 0 0.0475" diaginertia="1e-4 1e-4 1e-4"/> -->
      <geom class="palm_collision" />
      <!-- First finger -->
      <body name="ff_base" pos="0 0.0435 -0.001542" quat="0.999048 -0.0436194 0 0">
        <inertial pos="-0.0007781271910118962 -1.0286743408841952e-05 0.008282493391110582" quat="0.6841326101854546 0.6859359498814095 -0.17537455170697086 0.17520904929456904" mass="0.007232016347383475" diaginertia="7.653767224813168e-07 6.888429436635301e-07 3.5504569156164053e-07" />
        <joint name="ffj0" class="base" />
        <geom class="base_collision" />
        <body name="ff_proximal" pos="0 0 0.0164">
          <inertial pos="2.7523314156755777e-08 -9.059553557254605e-05 0.026999769560836905" quat="0.9999999999790816 -3.0623087220244254e-06 -2.892041102960934e-07 5.689940255966184e-06" mass="0.027276122961992576" diaginertia="1.186235929449324e-05 1.1276808321708287e-05 2.2658685230978552e-06" />
          <joint name="ffj1" class="proximal" />
          <geom class="proximal_collision" />
          <body name="ff_medial" pos="0 0 0.054">
            <inertial pos="-0.0001928815783625245 -7.790416435507658e-05 0.022586011487054032" quat="0.9999030079989494 -0.00028700541262426967 0.01392347994483336 0.0001700846020629234" mass="0.018463745682152265" diaginertia="4.287327408585666e-06 3.6356421951057807e-06 1.67366982484321e-06" />
            <joint name="ffj2" class="medial" />
            <geom class="medial_collision" />
            <body name="ff_distal" pos="0 0 0.0384">
              <inertial pos="-0.0005208061494458402 -3.324990719006197e-06 0.007251289722540718" quat="0.6877523817845105 0.6877181342115023 0.16445224943677494 -0.16430425095404438" mass="0.007512311694969166" diaginertia="7.963795279838581e-07 7.281657882488339e-07 3.777520980891237e-07" />
              <joint name="ffj3" class="distal" />
              <geom class="distal_collision" />
              <body name="ff_tip">
                <inertial pos="-3.893121452535822e-19 1.8180142632124828e-19 0.026537503987435297" quat="0.6538398916270131 0.0 0.0 0.7566329335398881" mass="0.011261033851578018" diaginertia="1.0638452597317713e-06 1.0638418295253333e-06 9.985703431921828e-07" />
                <geom class="fingertip_collision" />
              </body>
            </body>
          </body>
        </body>
      </body>
      <!-- Middle finger -->
      <body name="mf_base" pos="0 0 0.0007">
        <inertial pos="-0.0007781271910118962 -1.0286743408841952e-05 0.008282493391110582" quat="0.6841326101854546 0.6859359498814095 -0.17537455170697086 0.17520904929456904" mass="0.007232016347383475" diaginertia="7.653767224813168e-07 6.888429436635301e-07 3.5504569156164053e-07" />
        <joint name="mfj0" class="base" />
        <geom class="base_collision" />
        <body name="mf_proximal" pos="0 0 0.0164">
          <inertial pos="2.7523314156755777e-08 -9.059553557254605e-05 0.026999769560836905" quat="0.9999999999790816 -3.0623087220244254e-06 -2.892041102960934e-07 5.689940255966184e-06" mass="0.027276122961992576" diaginertia="1.186235929449324e-05 1.1276808321708287e-05 2.2658685230978552e-06" />
          <joint name="mfj1" class="proximal" />
          <geom class="proximal_collision" />
          <body name="mf_medial" pos="0 0 0.054">
            <inertial pos="-0.0001928815783625245 -7.790416435507658e-05 0.022586011487054032" quat="0.9999030079989494 -0.00028700541262426967 0.01392347994483336 0.0001700846020629234" mass="0.018463745682152265" diaginertia="4.287327408585666e-06 3.6356421951057807e-06 1.67366982484321e-06" />
            <joint name="mfj2" class="medial" />
            <geom class="medial_collision" />
            <body name="mf_distal" pos="0 0 0.0384">
              <inertial pos="-0.0005208061494458402 -3.324990719006197e-06 0.007251289722540718" quat="0.6877523817845105 0.6877181342115023 0.16445224943677494 -0.16430425095404438" mass="0.007512311694969166" diaginertia="7.963795279838581e-07 7.281657882488339e-07 3.777520980891237e-07" />
              <joint name="mfj3" class="distal" />
              <geom class="distal_collision" />
              <body name="mf_tip">
                <inertial pos="-3.893121452535822e-19 1.8180142632124828e-19 0.026537503987435297" quat="0.6538398916270131 0.0 0.0 0.7566329335398881" mass="0.011261033851578018" diaginertia="1.0638452597317713e-06 1.0638418295253333e-06 9.985703431921828e-07" />
                <geom class="fingertip_collision" />
              </body>
            </body>
          </body>
        </body>
      </body>
      <!-- Ring finger -->
      <body name="rf_base" pos="0 -0.0435 -0.001542" quat="0.999048 0.0436194 0 0">
        <inertial pos="-0.0007781271910118962 -1.0286743408841952e-05 0.008282493391110582" quat="0.6841326101854546 0.6859359498814095 -0.17537455170697086 0.17520904929456904" mass="0.007232016347383475" diaginertia="7.653767224813168e-07 6.888429436635301e-07 3.5504569156164053e-07" />
        <joint name="rfj0" class="base" />
        <geom class="base_collision" />
        <body name="rf_proximal" pos="0 0 0.0164">
          <inertial pos="2.7523314156755777e-08 -9.059553557254605e-05 0.026999769560836905" quat="0.9999999999790816 -3.0623087220244254e-06 -2.892041102960934e-07 5.689940255966184e-06" mass="0.027276122961992576" diaginertia="1.186235929449324e-05 1.1276808321708287e-05 2.2658685230978552e-06" />
          <joint name="rfj1" class="proximal" />
          <geom class="proximal_collision" />
          <body name="rf_medial" pos="0 0 0.054">
            <inertial pos="-0.0001928815783625245 -7.790416435507658e-05 0.022586011487054032" quat="0.9999030079989494 -0.00028700541262426967 0.01392347994483336 0.0001700846020629234" mass="0.018463745682152265" diaginertia="4.287327408585666e-06 3.6356421951057807e-06 1.67366982484321e-06" />
            <joint name="rfj2" class="medial" />
            <geom class="medial_collision" />
            <body name="rf_distal" pos="0 0 0.0384">
              <inertial pos="-0.0005208061494458402 -3.324990719006197e-06 0.007251289722540718" quat="0.6877523817845105 0.6877181342115023 0.16445224943677494 -0.16430425095404438" mass="0.007512311694969166" diaginertia="7.963795279838581e-07 7.281657882488339e-07 3.777520980891237e-07" />
              <joint name="rfj3" class="distal" />
              <geom class="distal_collision" />
              <body name="rf_tip">
                <inertial pos="-3.893121452535822e-19 1.8180142632124828e-19 0.026537503987435297" quat="0.6538398916270131 0.0 0.0 0.7566329335398881" mass="0.011261033851578018" diaginertia="1.0638452597317713e-06 1.0638418295253333e-06 9.985703431921828e-07" />
                <geom class="fingertip_collision" />
              </body>
            </body>
          </body>
        </body>
      </body>
      <!-- Thumb -->
      <body name="th_base" pos="-0.0182 0.019333 -0.045987" quat="0.477714 -0.521334 -0.521334 -0.477714">
        <inertial pos="-0.017915130251865922 0.008024409841292707 0.012314137373848576" quat="0.7009027435179171 0.0591414020330797 -0.06316527509081005 0.7079885498490228" mass="0.03825814029144496" diaginertia="1.075320926588951e-05 9.165586003326525e-06 7.109078222660699e-06" />
        <joint name="thj0" class="thumb_base" />
        <geom class="thumb_base_collision" />
        <body name="th_proximal" pos="-0.027 0.005 0.0399">
          <inertial pos="-0.0007820268799967176 -1.0249416100849902e-05 0.008104545030739431" quat="0.6839184890921568 0.6857195591895802 -0.17621659062922299 0.17604516355118519" mass="0.007219312204709229" diaginertia="7.6374855769863e-07 6.873998623535495e-07 3.539314981617422e-07" />
          <joint name="thj1" class="thumb_proximal" />
          <geom class="thumb_proximal_collision" />
          <body name="th_medial" pos="0 0 0.0177">
            <inertial pos="-0.00016433628222013963 1.7148155662694363e-05 0.02111191711370514" quat="0.9999598135262157 3.0351017824679756e-05 -0.008964240142190901 0.0001131817352229938" mass="0.02249647238324461" diaginertia="7.527637083349757e-06 6.5833260229476764e-06 2.1410643639953846e-06" />
            <joint name="thj2" class="thumb_medial" />
            <geom class="thumb_medial_collision" />
            <body name="th_distal" pos="0 0 0.0514">
              <inertial pos="8.94397764075468e-16 3.6770570119215697e-06 0.013075033292320726" quat="0.9999981076315833 0.0019454390898605213 0.0 0.0" mass="0.016334496716118523" diaginertia="2.9137771133437533e-06 2.590203203671206e-06 1.3565169663211953e-06" />
              <joint name="thj3" class="thumb_distal" />
              <geom class="thumb_distal_collision" />
              <body name="th_tip">
                <inertial pos="-3.893121452535822e-19 1.8180142632124828e-19 0.04213750398743529" quat="0.6538398916270131 0.0 0.0 0.7566329335398881" mass="0.011261033851578018" diaginertia="1.0638452597317713e-06 1.0638418295253333e-06 9.985703431921828e-07" />
                <geom class="thumbtip_collision" />
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <contact>
    <exclude body1="palm" body2="ff_base" />
    <exclude body1="palm" body2="mf_base" />
    <exclude body1="palm" body2="rf_base" />
    <exclude body1="palm" body2="th_base" />
    <exclude body1="palm" body2="th_proximal" />
  </contact>
  <actuator>
    <position name="ffa0" joint="ffj0" class="base" />
    <position name="ffa1" joint="ffj1" class="proximal" />
    <position name="ffa2" joint="ffj2" class="medial" />
    <position name="ffa3" joint="ffj3" class="distal" />
    <position name="mfa0" joint="mfj0" class="base" />
    <position name="mfa1" joint="mfj1" class="proximal" />
    <position name="mfa2" joint="mfj2" class="medial" />
    <position name="mfa3" joint="mfj3" class="distal" />
    <position name="rfa0" joint="rfj0" class="base" />
    <position name="rfa1" joint="rfj1" class="proximal" />
    <position name="rfa2" joint="rfj2" class="medial" />
    <position name="rfa3" joint="rfj3" class="distal" />
    <position name="tha0" joint="thj0" class="thumb_base" />
    <position name="tha1" joint="thj1" class="thumb_proximal" />
    <position name="tha2" joint="thj2" class="thumb_medial" />
    <position name="tha3" joint="thj3" class="thumb_distal" />
  </actuator>
</mujoco>