<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Vessel" guid="{ed9e2f0a-912c-d55f-0b32-aef7e3240edf}" description="A platform supply vessel that feels the load: linear 6-DOF seakeeping (mass and added mass, hydrostatic restoring, linear damping, station-keeping springs, wave excitation consistent with ShipMotion&apos;s RAOs) driven by the cable robot&apos;s load at the crane point, giving the crane point&apos;s motion as the robot&apos;s rotator inputs" version="0.2.0" generationTool="two-stage-cable-robot 0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Vessel" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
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
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
  <DefaultExperiment startTime="0" stopTime="20" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="rotator.force.north" valueReference="0" description="External force on the vessel at the crane point, in N (NED): the robot&apos;s rotator.force.north" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.force.east" valueReference="1" description="External force on the vessel at the crane point, in N (NED): the robot&apos;s rotator.force.east" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.force.down" valueReference="2" description="External force on the vessel at the crane point, in N (NED): the robot&apos;s rotator.force.down" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.moment.north" valueReference="3" description="External moment on the vessel about the crane point, in N (NED): the robot&apos;s rotator.moment.north" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.moment.east" valueReference="4" description="External moment on the vessel about the crane point, in N (NED): the robot&apos;s rotator.moment.east" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.moment.down" valueReference="5" description="External moment on the vessel about the crane point, in N (NED): the robot&apos;s rotator.moment.down" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.north" valueReference="6" description="Crane point (rotator O_A), north coordinate in N (NED)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.east" valueReference="7" description="Crane point (rotator O_A), east coordinate in N (NED)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.down" valueReference="8" description="Crane point (rotator O_A), down coordinate in N (NED)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.roll" valueReference="9" description="Vessel roll angle (zyx Euler)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.pitch" valueReference="10" description="Vessel pitch angle (zyx Euler)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.yaw" valueReference="11" description="Vessel yaw angle (zyx Euler)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.v_north" valueReference="12" description="Time derivative of rotator.north" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.v_east" valueReference="13" description="Time derivative of rotator.east" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.v_down" valueReference="14" description="Time derivative of rotator.down" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.roll_rate" valueReference="15" description="Time derivative of rotator.roll" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.pitch_rate" valueReference="16" description="Time derivative of rotator.pitch" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.yaw_rate" valueReference="17" description="Time derivative of rotator.yaw" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.a_north" valueReference="18" description="Second time derivative of rotator.north" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.a_east" valueReference="19" description="Second time derivative of rotator.east" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.a_down" valueReference="20" description="Second time derivative of rotator.down" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.roll_acc" valueReference="21" description="Second time derivative of rotator.roll" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.pitch_acc" valueReference="22" description="Second time derivative of rotator.pitch" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.yaw_acc" valueReference="23" description="Second time derivative of rotator.yaw" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.down" valueReference="24" description="Heave (down) of the reference point from its calm-water equilibrium" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.roll" valueReference="25" description="Roll (heel) of the vessel, starboard down" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.pitch" valueReference="26" description="Pitch (trim) of the vessel, bow up" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.water_density" valueReference="27" description="Water density rho (sea water, ITTC standard value)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1025" unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.mass" valueReference="28" description="Displacement mass m without the crane&apos;s load (8,000 t: an 85 m platform supply vessel, L 85 m, B 19 m, d 6.5 m, C_B 0.74)" causality="parameter" variability="fixed" initial="exact">
      <Real start="8000000" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.waterplane_area" valueReference="29" description="Waterplane area A_wp = C_wp L B, C_wp = 0.85; heave stiffness rho g A_wp" causality="parameter" variability="fixed" initial="exact">
      <Real start="1373" unit="m2"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.gm_transverse" valueReference="30" description="Transverse metacentric height GM_T (&gt; 0; roll period 11 s by the IMO weather criterion&apos;s formula); roll stiffness rho g V GM_T" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.95" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.gm_longitudinal" valueReference="31" description="Longitudinal metacentric height GM_L (KB + BM_L - KG by the usual design estimates); pitch stiffness rho g V GM_L" causality="parameter" variability="fixed" initial="exact">
      <Real start="88.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.gyradius.roll" valueReference="32" description="Dry radius of gyration about the roll axis (0.37 B)" causality="parameter" variability="fixed" initial="exact">
      <Real start="7.03" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.gyradius.pitch" valueReference="33" description="Dry radius of gyration about the pitch axis (0.25 L)" causality="parameter" variability="fixed" initial="exact">
      <Real start="21.25" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.gyradius.yaw" valueReference="34" description="Dry radius of gyration about the yaw axis (0.25 L)" causality="parameter" variability="fixed" initial="exact">
      <Real start="21.25" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.added_mass.surge" valueReference="35" description="Constant added mass in surge (5 % of m)" causality="parameter" variability="fixed" initial="exact">
      <Real start="400000" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.added_mass.sway" valueReference="36" description="Constant added mass in sway (strip theory, rho pi d^2 / 2 per metre)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5780000" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.added_mass.heave" valueReference="37" description="Constant added mass in heave (heave period 7 s of the RAO)" causality="parameter" variability="fixed" initial="exact">
      <Real start="9136000" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.added_mass.roll" valueReference="38" description="Constant added inertia in roll (roll period 11 s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="73700000" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.added_mass.pitch" valueReference="39" description="Constant added inertia in pitch (pitch period 6.5 s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3820000000" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.added_mass.yaw" valueReference="40" description="Constant added inertia in yaw (a22 L^2 / 12)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3480000000" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.damping_ratio.surge" valueReference="41" description="Linear damping of surge as a ratio of critical (a DP loop near critical)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.damping_ratio.sway" valueReference="42" description="Linear damping of sway as a ratio of critical" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.damping_ratio.heave" valueReference="43" description="Linear damping of heave as a ratio of critical (the RAO&apos;s zeta3)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.damping_ratio.roll" valueReference="44" description="Linear damping of roll as a ratio of critical (the RAO&apos;s zeta4)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.damping_ratio.pitch" valueReference="45" description="Linear damping of pitch as a ratio of critical (the RAO&apos;s zeta5)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.damping_ratio.yaw" valueReference="46" description="Linear damping of yaw as a ratio of critical" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.station_period.surge" valueReference="47" description="Natural period of the station-keeping spring in surge (DP or soft mooring, 100-150 s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="100" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.station_period.sway" valueReference="48" description="Natural period of the station-keeping spring in sway" causality="parameter" variability="fixed" initial="exact">
      <Real start="100" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.station_period.yaw" valueReference="49" description="Natural period of the station-keeping spring in yaw" causality="parameter" variability="fixed" initial="exact">
      <Real start="100" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.crane_point.x" valueReference="50" description="Crane point (the robot&apos;s rotator origin) from the reference point (centre of flotation at the waterline), x forward in ship axes" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.crane_point.y" valueReference="51" description="Crane point from the reference point, y starboard in ship axes" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.crane_point.z" valueReference="52" description="Crane point from the reference point, z down in ship axes (negative: above the waterline)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.heel_limit" valueReference="53" description="Largest heel or trim a step accepts (deck-edge immersion); beyond it the step ends with fmi2Discard" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2617993877991494" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sea.hs" valueReference="54" description="Significant wave height Hs; 0 = calm water (default: sea state 4, as ShipMotion)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.9" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sea.tp" valueReference="55" description="Peak period Tp of the JONSWAP spectrum" causality="parameter" variability="fixed" initial="exact">
      <Real start="8.8" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="sea.heading" valueReference="56" description="Direction the waves come from relative to the bow, positive to starboard" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.6981317007977318" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sea.seed" valueReference="57" description="Seed of the wave components (the same seed and sea state as ShipMotion give the same waves)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.components" valueReference="58" description="Number of regular wave components" causality="parameter" variability="fixed" initial="exact">
      <Integer start="200"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.settle" valueReference="59" description="Start at the static equilibrium under the load inputs given in initialization mode (else at the calm-water equilibrium, the load taking effect from the first step)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.period.heave" valueReference="60" description="Undamped natural heave period 2 pi sqrt((m + A33) / (rho g A_wp))" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.period.roll" valueReference="61" description="Undamped natural roll period 2 pi sqrt((I44 + A44) / (rho g V GM_T))" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.period.pitch" valueReference="62" description="Undamped natural pitch period 2 pi sqrt((I55 + A55) / (rho g V GM_L))" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
