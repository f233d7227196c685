<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ShipMotion" guid="{6b71fb17-5ce8-993e-1c64-be50d50d31d5}" description="6-DOF motion of a point on a supply vessel from a sea state (JONSWAP or Pierson-Moskowitz waves through heave, roll and pitch RAOs) or from prescribed sinusoids, named to connect to the cable robot&apos;s rotator inputs" version="0.2.0" generationTool="two-stage-cable-robot 0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ShipMotion" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Lifecycle events: instantiation, initialization, reset, termination"/>
    <Category name="logStatusWarning" description="Warnings: the call succeeded with a problem (e.g. the step log failed)"/>
    <Category name="logStatusDiscard" description="Discarded steps: the step did not reach its end, the host may retry"/>
    <Category name="logStatusError" description="Refused calls and failed steps, with the offending value"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance is unusable"/>
    <Category name="logDebug" description="Verbose diagnostics"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="rotator.north" valueReference="0" description="Tracked point (rotator O_A), north coordinate in N (NED)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.east" valueReference="1" description="Tracked point (rotator O_A), east coordinate in N (NED)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.down" valueReference="2" description="Tracked point (rotator O_A), down coordinate in N (NED)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.roll" valueReference="3" description="Ship roll angle (zyx Euler, Eq. 1)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.pitch" valueReference="4" description="Ship pitch angle (zyx Euler, Eq. 1)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.yaw" valueReference="5" description="Ship yaw angle (zyx Euler, Eq. 1)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.v_north" valueReference="6" description="Time derivative of rotator.north" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.v_east" valueReference="7" description="Time derivative of rotator.east" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.v_down" valueReference="8" description="Time derivative of rotator.down" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.roll_rate" valueReference="9" description="Time derivative of rotator.roll (Euler angle rate)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.pitch_rate" valueReference="10" description="Time derivative of rotator.pitch (Euler angle rate)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.yaw_rate" valueReference="11" description="Time derivative of rotator.yaw (Euler angle rate)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.a_north" valueReference="12" description="Second time derivative of rotator.north" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.a_east" valueReference="13" description="Second time derivative of rotator.east" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.a_down" valueReference="14" description="Second time derivative of rotator.down" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.roll_acc" valueReference="15" description="Second time derivative of rotator.roll" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.pitch_acc" valueReference="16" description="Second time derivative of rotator.pitch" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.yaw_acc" valueReference="17" description="Second time derivative of rotator.yaw" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wave.elevation" valueReference="18" description="Wave elevation (up) at the ship&apos;s reference point; 0 unless ship.mode = 0" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ship.mode" valueReference="19" description="Motion source: 0 = irregular waves from sea.* through rao.*; 1 = the paper&apos;s heave, down = 1 m sin(0.5 pi t); 2 = one sinusoid per axis from sine.*" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="sea.hs" valueReference="20" description="Significant wave height Hs = 4 sqrt(m0) (default: sea state 4)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.9" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.tp" valueReference="21" description="Peak period Tp of the wave spectrum (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="8.8" unit="s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.heading" valueReference="22" description="Direction the waves come from, relative to the bow, positive to starboard: 0 = head seas, pi/2 = beam seas from starboard, pi = following seas" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.6981317007977318" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sea.spectrum" valueReference="23" description="Wave spectrum: 0 = JONSWAP with peak factor sea.gamma, 1 = Pierson-Moskowitz" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="sea.gamma" valueReference="24" description="JONSWAP peak enhancement factor gamma (1 = Pierson-Moskowitz shape)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.3" min="1" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="sea.seed" valueReference="25" description="Seed of the ChaCha8 generator of the wave frequencies and phases: the same seed gives the same motion" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="2147483647"/>
    </ScalarVariable>
    <ScalarVariable name="sea.components" valueReference="26" description="Number of regular wave components (equal frequency bins, a random frequency inside each)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="200" min="1" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="sea.omega_min" valueReference="27" description="Lower end of the components&apos; frequency band; 0 = 0.5 omega_p" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.omega_max" valueReference="28" description="Upper end of the components&apos; frequency band; 0 = 5 omega_p" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rao.heave_period" valueReference="29" description="Heave natural period T3 of the RAO&apos;s second-order filter (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real start="7" unit="s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rao.heave_damping" valueReference="30" description="Heave damping ratio zeta3 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rao.roll_period" valueReference="31" description="Roll natural period T4 (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real start="11" unit="s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rao.roll_damping" valueReference="32" description="Roll damping ratio zeta4 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rao.roll_slope_factor" valueReference="33" description="Effective wave slope coefficient kappa of roll" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.75" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rao.pitch_period" valueReference="34" description="Pitch natural period T5 (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real start="6.5" unit="s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rao.pitch_damping" valueReference="35" description="Pitch damping ratio zeta5 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rao.draft" valueReference="36" description="Draft d of the depth factor exp(-k d) of every RAO" causality="parameter" variability="fixed" initial="exact">
      <Real start="6" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="ship.point.x" valueReference="37" description="Tracked point (the rotator) relative to the ship&apos;s reference point, x in ship axes (x forward, y starboard, z down)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ship.point.y" valueReference="38" description="Tracked point (the rotator) relative to the ship&apos;s reference point, y in ship axes (x forward, y starboard, z down)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ship.point.z" valueReference="39" description="Tracked point (the rotator) relative to the ship&apos;s reference point, z in ship axes (x forward, y starboard, z down)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sine.north.amplitude" valueReference="40" description="ship.mode 2: amplitude of the north sinusoid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sine.north.omega" valueReference="41" description="ship.mode 2: angular frequency of the north sinusoid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="sine.north.phase" valueReference="42" description="ship.mode 2: phase of the north sinusoid (amplitude sin(omega t + phase))" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sine.north.offset" valueReference="43" description="ship.mode 2: constant offset of north" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sine.east.amplitude" valueReference="44" description="ship.mode 2: amplitude of the east sinusoid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sine.east.omega" valueReference="45" description="ship.mode 2: angular frequency of the east sinusoid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="sine.east.phase" valueReference="46" description="ship.mode 2: phase of the east sinusoid (amplitude sin(omega t + phase))" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sine.east.offset" valueReference="47" description="ship.mode 2: constant offset of east" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sine.down.amplitude" valueReference="48" description="ship.mode 2: amplitude of the down sinusoid" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sine.down.omega" valueReference="49" description="ship.mode 2: angular frequency of the down sinusoid" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5707963267948966" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="sine.down.phase" valueReference="50" description="ship.mode 2: phase of the down sinusoid (amplitude sin(omega t + phase))" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sine.down.offset" valueReference="51" description="ship.mode 2: constant offset of down" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sine.roll.amplitude" valueReference="52" description="ship.mode 2: amplitude of the roll sinusoid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sine.roll.omega" valueReference="53" description="ship.mode 2: angular frequency of the roll sinusoid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="sine.roll.phase" valueReference="54" description="ship.mode 2: phase of the roll sinusoid (amplitude sin(omega t + phase))" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sine.roll.offset" valueReference="55" description="ship.mode 2: constant offset of roll" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sine.pitch.amplitude" valueReference="56" description="ship.mode 2: amplitude of the pitch sinusoid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sine.pitch.omega" valueReference="57" description="ship.mode 2: angular frequency of the pitch sinusoid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="sine.pitch.phase" valueReference="58" description="ship.mode 2: phase of the pitch sinusoid (amplitude sin(omega t + phase))" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sine.pitch.offset" valueReference="59" description="ship.mode 2: constant offset of pitch" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sine.yaw.amplitude" valueReference="60" description="ship.mode 2: amplitude of the yaw sinusoid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sine.yaw.omega" valueReference="61" description="ship.mode 2: angular frequency of the yaw sinusoid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="sine.yaw.phase" valueReference="62" description="ship.mode 2: phase of the yaw sinusoid (amplitude sin(omega t + phase))" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sine.yaw.offset" valueReference="63" description="ship.mode 2: constant offset of yaw" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="stats.heave_std" valueReference="64" description="Theoretical standard deviation of heave at the reference point: sqrt of the integral of S(omega) |RAO|^2 (ship.mode 0) or amplitude / sqrt(2) (modes 1, 2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stats.roll_std" valueReference="65" description="Theoretical standard deviation of roll at the reference point: sqrt of the integral of S(omega) |RAO|^2 (ship.mode 0) or amplitude / sqrt(2) (modes 1, 2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="stats.pitch_std" valueReference="66" description="Theoretical standard deviation of pitch at the reference point: sqrt of the integral of S(omega) |RAO|^2 (ship.mode 0) or amplitude / sqrt(2) (modes 1, 2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="receiver.enabled" valueReference="67" description="A second ship (the receiver) lies alongside in the same sea (ship.mode 0): the target.* outputs follow the landing point on its deck (docs/control.md, ship to ship); off: they give the paper&apos;s set point" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="receiver.north" valueReference="68" description="The receiver&apos;s reference point north of this ship&apos;s (its mean position in N)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="receiver.east" valueReference="69" description="The receiver&apos;s reference point east of this ship&apos;s (30 m: alongside to starboard, fixtures/ship-to-ship.toml)" causality="parameter" variability="fixed" initial="exact">
      <Real start="30" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="receiver.heading" valueReference="70" description="The receiver&apos;s bow from north, positive towards east (this ship&apos;s bow points north); it meets the waves from sea.heading - receiver.heading with the RAOs rao.*" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="receiver.deck.x" valueReference="71" description="The landing point on the receiver&apos;s deck, x in its ship axes (x forward, y starboard, z down) from its reference point" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="receiver.deck.y" valueReference="72" description="The landing point on the receiver&apos;s deck, y in its ship axes (x forward, y starboard, z down) from its reference point" causality="parameter" variability="fixed" initial="exact">
      <Real start="-8" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="receiver.deck.z" valueReference="73" description="The landing point on the receiver&apos;s deck, z in its ship axes (x forward, y starboard, z down) from its reference point" causality="parameter" variability="fixed" initial="exact">
      <Real start="-3" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="landing.height" valueReference="74" description="Height of the end-effector&apos;s set point above the deck point, along the deck&apos;s normal, while holding" causality="parameter" variability="fixed" initial="exact">
      <Real start="2" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="landing.hold" valueReference="75" description="Time from the start the load holds at landing.height" causality="parameter" variability="fixed" initial="exact">
      <Real start="60" unit="s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="landing.lowering" valueReference="76" description="Duration of the lowering onto the deck point (&gt; 0; a quintic smoothstep), after which the set point stays on it" causality="parameter" variability="fixed" initial="exact">
      <Real start="20" unit="s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="landing.spreader_above" valueReference="77" description="Height of the spreader&apos;s set point above the end-effector&apos;s, in A (&gt; 0; the paper&apos;s set points: 4)" causality="parameter" variability="fixed" initial="exact">
      <Real start="4" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.x" valueReference="78" description="spreader&apos;s set point x in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.y" valueReference="79" description="spreader&apos;s set point y in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.z" valueReference="80" description="spreader&apos;s set point z in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.roll" valueReference="81" description="spreader&apos;s set point roll in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.pitch" valueReference="82" description="spreader&apos;s set point pitch in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.yaw" valueReference="83" description="spreader&apos;s set point yaw in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.x" valueReference="84" description="effector&apos;s set point x in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.y" valueReference="85" description="effector&apos;s set point y in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.z" valueReference="86" description="effector&apos;s set point z in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.roll" valueReference="87" description="effector&apos;s set point roll in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.pitch" valueReference="88" description="effector&apos;s set point pitch in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.yaw" valueReference="89" description="effector&apos;s set point yaw in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.v_x" valueReference="90" description="Rate of the spreader&apos;s set point x in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.v_y" valueReference="91" description="Rate of the spreader&apos;s set point y in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.v_z" valueReference="92" description="Rate of the spreader&apos;s set point z in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.roll_rate" valueReference="93" description="Rate of the spreader&apos;s set point roll in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.pitch_rate" valueReference="94" description="Rate of the spreader&apos;s set point pitch in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.yaw_rate" valueReference="95" description="Rate of the spreader&apos;s set point yaw in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.v_x" valueReference="96" description="Rate of the effector&apos;s set point x in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.v_y" valueReference="97" description="Rate of the effector&apos;s set point y in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.v_z" valueReference="98" description="Rate of the effector&apos;s set point z in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.roll_rate" valueReference="99" description="Rate of the effector&apos;s set point roll in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.pitch_rate" valueReference="100" description="Rate of the effector&apos;s set point pitch in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.yaw_rate" valueReference="101" description="Rate of the effector&apos;s set point yaw in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.a_x" valueReference="102" description="Acceleration of the spreader&apos;s set point x in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.a_y" valueReference="103" description="Acceleration of the spreader&apos;s set point y in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.a_z" valueReference="104" description="Acceleration of the spreader&apos;s set point z in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.roll_acc" valueReference="105" description="Acceleration of the spreader&apos;s set point roll in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.pitch_acc" valueReference="106" description="Acceleration of the spreader&apos;s set point pitch in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.yaw_acc" valueReference="107" description="Acceleration of the spreader&apos;s set point yaw in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.a_x" valueReference="108" description="Acceleration of the effector&apos;s set point x in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.a_y" valueReference="109" description="Acceleration of the effector&apos;s set point y in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.a_z" valueReference="110" description="Acceleration of the effector&apos;s set point z in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.roll_acc" valueReference="111" description="Acceleration of the effector&apos;s set point roll in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.pitch_acc" valueReference="112" description="Acceleration of the effector&apos;s set point pitch in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.yaw_acc" valueReference="113" description="Acceleration of the effector&apos;s set point yaw in the rotator frame A: the landing point on the receiver&apos;s deck while receiver.enabled, else the paper&apos;s (connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="landing.hover" valueReference="114" description="Where the load hovers: 0 = at landing.height above the deck point along its normal, following the deck in A (the default); 1 = still in N above the deck point&apos;s mean position (the receiver&apos;s placement with the deck lever, at the mean deck height raised by landing.height), level with the receiver&apos;s mean heading, kept landing.hover_clearance above the deck plane (rising with it, smoothly, when its heave would eat the clearance); the lowering then comes down from that hover onto the deck point (docs/control.md, landing)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="landing.hover_clearance" valueReference="115" description="landing.hover 1: the least height of the still hover above the deck plane, along its normal (at most the hover&apos;s own height; default 1 m, a task choice: half the default landing.height, so that at sea state 4, a relative heave of about 0.4 m standard deviation, the load holds still but for crests of more than 2.5 standard deviations, and it stays far above a tracking error of centimetres)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="landing.strategy" valueReference="116" description="When the load comes down: 0 = lowered at once when landing.hold ends (the default); 1 = lowered to landing.standby, held there, and brought down at landing.descent_speed only when the predictor (fitted online to the relative deck motion&apos;s past) forecasts a closing speed at arrival within landing.impact_speed_min..max and a lateral offset within landing.lateral_max; after landing.wait_max without one the task gives up (landing.gave_up)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="landing.profile" valueReference="117" description="Shape of the lowering (for strategy 1: of the lowering to landing.standby; its final descent is at constant speed): 0 = quintic smoothstep over landing.lowering (the default); 1 = constant landing.descent_speed with 0.5 s smooth blends at both ends (continuous rate and acceleration), the speed held down to the deck plane so that the load meets the deck at it and the closing blend past the deck (the set point comes to rest landing.descent_speed x 0.25 s below it, where the set-down mode has taken over), landing.lowering then unused" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="landing.standby" valueReference="118" description="Strategy 1: the height above the deck the load waits at before the final descent (at most landing.height; default 0.5 m, a task choice: with landing.descent_speed the final descent takes 5-8 s, short enough for the predictor&apos;s forecast)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="landing.descent_speed" valueReference="119" description="The constant speed of strategy 1&apos;s final descent and of landing.profile 1 (&gt; 0; default 0.08 m/s, a task choice: from the 0.5 m standby onto the deck in 6.5 s with the first blend, within the 5-8 s of the final descent)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.08" unit="m/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="landing.impact_speed_min" valueReference="120" description="Strategy 1: the least closing speed between the load and the deck at arrival the forecast may give (the deck not falling away from the load; default 0: the deck&apos;s relative vertical speed at most landing.descent_speed downwards)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="landing.impact_speed_max" valueReference="121" description="Strategy 1: the largest closing speed between the load and the deck at arrival the forecast may give (&gt; landing.impact_speed_min; default 0.16 m/s: the deck&apos;s relative vertical speed at most landing.descent_speed upwards, a task choice)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.16" unit="m/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="landing.lateral_max" valueReference="122" description="Strategy 1: the largest horizontal offset at arrival the forecast may give, of the deck point from where the load is held (landing.hover 1: its still point; 0: the deck point&apos;s mean in A over the predictor&apos;s window); default 0.3 m, a task choice" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="landing.wait_max" valueReference="123" description="Strategy 1: the longest wait at landing.standby before the task gives up, a failed operation (finite, &gt; 0; default 120 s, a task choice: about 14 peak periods of sea state 4, some 28 quiet instants of the relative heave)" causality="parameter" variability="fixed" initial="exact">
      <Real start="120" unit="s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="deck.x" valueReference="124" description="The receiving deck&apos;s landing point, x coordinate in the rotator frame A, while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="deck.y" valueReference="125" description="The receiving deck&apos;s landing point, y coordinate in the rotator frame A, while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="deck.z" valueReference="126" description="The receiving deck&apos;s landing point, z coordinate in the rotator frame A, while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="deck.roll" valueReference="127" description="The receiving deck&apos;s roll angle in A (zyx Euler angles of ^A R_D, the deck frame in the receiver&apos;s axes, z down), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="deck.pitch" valueReference="128" description="The receiving deck&apos;s pitch angle in A (zyx Euler angles of ^A R_D, the deck frame in the receiver&apos;s axes, z down), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="deck.yaw" valueReference="129" description="The receiving deck&apos;s yaw angle in A (zyx Euler angles of ^A R_D, the deck frame in the receiver&apos;s axes, z down), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="deck.v_x" valueReference="130" description="Rate of deck.x in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="deck.v_y" valueReference="131" description="Rate of deck.y in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="deck.v_z" valueReference="132" description="Rate of deck.z in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="deck.roll_rate" valueReference="133" description="Rate of deck.roll in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="deck.pitch_rate" valueReference="134" description="Rate of deck.pitch in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="deck.yaw_rate" valueReference="135" description="Rate of deck.yaw in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="deck.a_x" valueReference="136" description="Acceleration of deck.x in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name: the robot holds the deck to second order between communication points)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="deck.a_y" valueReference="137" description="Acceleration of deck.y in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name: the robot holds the deck to second order between communication points)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="deck.a_z" valueReference="138" description="Acceleration of deck.z in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name: the robot holds the deck to second order between communication points)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="deck.roll_acc" valueReference="139" description="Acceleration of deck.roll in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name: the robot holds the deck to second order between communication points)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="deck.pitch_acc" valueReference="140" description="Acceleration of deck.pitch in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name: the robot holds the deck to second order between communication points)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="deck.yaw_acc" valueReference="141" description="Acceleration of deck.yaw in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot&apos;s input of the same name: the robot holds the deck to second order between communication points)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="landing.gave_up" valueReference="142" description="landing.strategy 1: true from the instant the task gave up, no quiet moment forecast within landing.wait_max at the standby height (a failed operation); false otherwise" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
