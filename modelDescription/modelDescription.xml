<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TwoStageCableRobot" guid="{e7a3ee65-9fce-653b-f548-df06e4d87371}" description="NIST two-stage cable robot (spreader B and end-effector C hung by 12 cables from a rotator on a moving ship) with the paper&apos;s sliding-mode controller" version="0.2.0" generationTool="two-stage-cable-robot 0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TwoStageCableRobot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="rad/s3">
      <BaseUnit s="-3" rad="1"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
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
    <ScalarVariable name="rotator.north" valueReference="0" description="Rotator origin O_A, north coordinate in N (NED)" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.east" valueReference="1" description="Rotator origin O_A, east coordinate in N (NED)" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.down" valueReference="2" description="Rotator origin O_A, down coordinate in N (NED)" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.roll" valueReference="3" description="Rotator roll angle (zyx Euler, Eq. 1)" causality="input" variability="continuous">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.pitch" valueReference="4" description="Rotator pitch angle (zyx Euler, Eq. 1)" causality="input" variability="continuous">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.yaw" valueReference="5" description="Rotator yaw angle (zyx Euler, Eq. 1)" causality="input" variability="continuous">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.v_north" valueReference="6" description="Rate of rotator.north (see rotator.derivatives)" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.v_east" valueReference="7" description="Rate of rotator.east (see rotator.derivatives)" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.v_down" valueReference="8" description="Rate of rotator.down (see rotator.derivatives)" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.roll_rate" valueReference="9" description="Rate of rotator.roll (see rotator.derivatives)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.pitch_rate" valueReference="10" description="Rate of rotator.pitch (see rotator.derivatives)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.yaw_rate" valueReference="11" description="Rate of rotator.yaw (see rotator.derivatives)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.a_north" valueReference="12" description="Acceleration of rotator.north (see rotator.derivatives)" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.a_east" valueReference="13" description="Acceleration of rotator.east (see rotator.derivatives)" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.a_down" valueReference="14" description="Acceleration of rotator.down (see rotator.derivatives)" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.roll_acc" valueReference="15" description="Acceleration of rotator.roll (see rotator.derivatives)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.pitch_acc" valueReference="16" description="Acceleration of rotator.pitch (see rotator.derivatives)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.yaw_acc" valueReference="17" description="Acceleration of rotator.yaw (see rotator.derivatives)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.x" valueReference="18" description="Desired spreader x in A" causality="input" variability="continuous">
      <Real start="0" unit="m" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.y" valueReference="19" description="Desired spreader y in A" causality="input" variability="continuous">
      <Real start="0" unit="m" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.z" valueReference="20" description="Desired spreader z in A" causality="input" variability="continuous">
      <Real start="6" unit="m" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.roll" valueReference="21" description="Desired spreader roll in A" causality="input" variability="continuous">
      <Real start="0" unit="rad" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.pitch" valueReference="22" description="Desired spreader pitch in A" causality="input" variability="continuous">
      <Real start="0" unit="rad" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.yaw" valueReference="23" description="Desired spreader yaw in A" causality="input" variability="continuous">
      <Real start="0" unit="rad" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.x" valueReference="24" description="Desired effector x in A" causality="input" variability="continuous">
      <Real start="0" unit="m" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.y" valueReference="25" description="Desired effector y in A" causality="input" variability="continuous">
      <Real start="0" unit="m" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.z" valueReference="26" description="Desired effector z in A" causality="input" variability="continuous">
      <Real start="10" unit="m" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.roll" valueReference="27" description="Desired effector roll in A" causality="input" variability="continuous">
      <Real start="0" unit="rad" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.pitch" valueReference="28" description="Desired effector pitch in A" causality="input" variability="continuous">
      <Real start="0" unit="rad" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.yaw" valueReference="29" description="Desired effector yaw in A" causality="input" variability="continuous">
      <Real start="0" unit="rad" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.v_x" valueReference="30" description="Feed-forward rate of the desired spreader x in A" causality="input" variability="continuous">
      <Real start="0" unit="m/s" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.v_y" valueReference="31" description="Feed-forward rate of the desired spreader y in A" causality="input" variability="continuous">
      <Real start="0" unit="m/s" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.v_z" valueReference="32" description="Feed-forward rate of the desired spreader z in A" causality="input" variability="continuous">
      <Real start="0" unit="m/s" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.roll_rate" valueReference="33" description="Feed-forward rate of the desired spreader roll in A" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.pitch_rate" valueReference="34" description="Feed-forward rate of the desired spreader pitch in A" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.yaw_rate" valueReference="35" description="Feed-forward rate of the desired spreader yaw in A" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.v_x" valueReference="36" description="Feed-forward rate of the desired effector x in A" causality="input" variability="continuous">
      <Real start="0" unit="m/s" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.v_y" valueReference="37" description="Feed-forward rate of the desired effector y in A" causality="input" variability="continuous">
      <Real start="0" unit="m/s" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.v_z" valueReference="38" description="Feed-forward rate of the desired effector z in A" causality="input" variability="continuous">
      <Real start="0" unit="m/s" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.roll_rate" valueReference="39" description="Feed-forward rate of the desired effector roll in A" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.pitch_rate" valueReference="40" description="Feed-forward rate of the desired effector pitch in A" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.yaw_rate" valueReference="41" description="Feed-forward rate of the desired effector yaw in A" causality="input" variability="continuous">
      <Real start="0" unit="rad/s" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.a_x" valueReference="42" description="Feed-forward acceleration of the desired spreader x in A" causality="input" variability="continuous">
      <Real start="0" unit="m/s2" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.a_y" valueReference="43" description="Feed-forward acceleration of the desired spreader y in A" causality="input" variability="continuous">
      <Real start="0" unit="m/s2" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.a_z" valueReference="44" description="Feed-forward acceleration of the desired spreader z in A" causality="input" variability="continuous">
      <Real start="0" unit="m/s2" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.roll_acc" valueReference="45" description="Feed-forward acceleration of the desired spreader roll in A" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.pitch_acc" valueReference="46" description="Feed-forward acceleration of the desired spreader pitch in A" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.spreader.yaw_acc" valueReference="47" description="Feed-forward acceleration of the desired spreader yaw in A" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.a_x" valueReference="48" description="Feed-forward acceleration of the desired effector x in A" causality="input" variability="continuous">
      <Real start="0" unit="m/s2" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.a_y" valueReference="49" description="Feed-forward acceleration of the desired effector y in A" causality="input" variability="continuous">
      <Real start="0" unit="m/s2" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.a_z" valueReference="50" description="Feed-forward acceleration of the desired effector z in A" causality="input" variability="continuous">
      <Real start="0" unit="m/s2" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.roll_acc" valueReference="51" description="Feed-forward acceleration of the desired effector roll in A" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.pitch_acc" valueReference="52" description="Feed-forward acceleration of the desired effector pitch in A" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="target.effector.yaw_acc" valueReference="53" description="Feed-forward acceleration of the desired effector yaw in A" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cable[1].tension" valueReference="54" description="Tension cable 1 carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable&apos;s with drives (winch.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[1].tension_cmd" valueReference="55" description="Tension of cable 1 commanded by the sliding-mode controller" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[1].length" valueReference="56" description="Length of cable 1 (over the pulley for cables 7-12)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[1].length_rate" valueReference="57" description="Pay-out rate of cable 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable[1].slack" valueReference="58" description="Cable 1: commanded tension below cable.tension_min during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[1].saturated" valueReference="59" description="Cable 1: commanded tension above cable.tension_max during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[2].tension" valueReference="60" description="Tension cable 2 carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable&apos;s with drives (winch.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[2].tension_cmd" valueReference="61" description="Tension of cable 2 commanded by the sliding-mode controller" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[2].length" valueReference="62" description="Length of cable 2 (over the pulley for cables 7-12)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[2].length_rate" valueReference="63" description="Pay-out rate of cable 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable[2].slack" valueReference="64" description="Cable 2: commanded tension below cable.tension_min during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[2].saturated" valueReference="65" description="Cable 2: commanded tension above cable.tension_max during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[3].tension" valueReference="66" description="Tension cable 3 carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable&apos;s with drives (winch.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[3].tension_cmd" valueReference="67" description="Tension of cable 3 commanded by the sliding-mode controller" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[3].length" valueReference="68" description="Length of cable 3 (over the pulley for cables 7-12)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[3].length_rate" valueReference="69" description="Pay-out rate of cable 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable[3].slack" valueReference="70" description="Cable 3: commanded tension below cable.tension_min during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[3].saturated" valueReference="71" description="Cable 3: commanded tension above cable.tension_max during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[4].tension" valueReference="72" description="Tension cable 4 carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable&apos;s with drives (winch.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[4].tension_cmd" valueReference="73" description="Tension of cable 4 commanded by the sliding-mode controller" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[4].length" valueReference="74" description="Length of cable 4 (over the pulley for cables 7-12)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[4].length_rate" valueReference="75" description="Pay-out rate of cable 4" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable[4].slack" valueReference="76" description="Cable 4: commanded tension below cable.tension_min during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[4].saturated" valueReference="77" description="Cable 4: commanded tension above cable.tension_max during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[5].tension" valueReference="78" description="Tension cable 5 carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable&apos;s with drives (winch.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[5].tension_cmd" valueReference="79" description="Tension of cable 5 commanded by the sliding-mode controller" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[5].length" valueReference="80" description="Length of cable 5 (over the pulley for cables 7-12)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[5].length_rate" valueReference="81" description="Pay-out rate of cable 5" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable[5].slack" valueReference="82" description="Cable 5: commanded tension below cable.tension_min during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[5].saturated" valueReference="83" description="Cable 5: commanded tension above cable.tension_max during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[6].tension" valueReference="84" description="Tension cable 6 carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable&apos;s with drives (winch.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[6].tension_cmd" valueReference="85" description="Tension of cable 6 commanded by the sliding-mode controller" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[6].length" valueReference="86" description="Length of cable 6 (over the pulley for cables 7-12)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[6].length_rate" valueReference="87" description="Pay-out rate of cable 6" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable[6].slack" valueReference="88" description="Cable 6: commanded tension below cable.tension_min during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[6].saturated" valueReference="89" description="Cable 6: commanded tension above cable.tension_max during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[7].tension" valueReference="90" description="Tension cable 7 carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable&apos;s with drives (winch.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[7].tension_cmd" valueReference="91" description="Tension of cable 7 commanded by the sliding-mode controller" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[7].length" valueReference="92" description="Length of cable 7 (over the pulley for cables 7-12)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[7].length_rate" valueReference="93" description="Pay-out rate of cable 7" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable[7].slack" valueReference="94" description="Cable 7: commanded tension below cable.tension_min during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[7].saturated" valueReference="95" description="Cable 7: commanded tension above cable.tension_max during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[8].tension" valueReference="96" description="Tension cable 8 carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable&apos;s with drives (winch.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[8].tension_cmd" valueReference="97" description="Tension of cable 8 commanded by the sliding-mode controller" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[8].length" valueReference="98" description="Length of cable 8 (over the pulley for cables 7-12)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[8].length_rate" valueReference="99" description="Pay-out rate of cable 8" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable[8].slack" valueReference="100" description="Cable 8: commanded tension below cable.tension_min during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[8].saturated" valueReference="101" description="Cable 8: commanded tension above cable.tension_max during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[9].tension" valueReference="102" description="Tension cable 9 carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable&apos;s with drives (winch.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[9].tension_cmd" valueReference="103" description="Tension of cable 9 commanded by the sliding-mode controller" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[9].length" valueReference="104" description="Length of cable 9 (over the pulley for cables 7-12)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[9].length_rate" valueReference="105" description="Pay-out rate of cable 9" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable[9].slack" valueReference="106" description="Cable 9: commanded tension below cable.tension_min during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[9].saturated" valueReference="107" description="Cable 9: commanded tension above cable.tension_max during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[10].tension" valueReference="108" description="Tension cable 10 carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable&apos;s with drives (winch.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[10].tension_cmd" valueReference="109" description="Tension of cable 10 commanded by the sliding-mode controller" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[10].length" valueReference="110" description="Length of cable 10 (over the pulley for cables 7-12)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[10].length_rate" valueReference="111" description="Pay-out rate of cable 10" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable[10].slack" valueReference="112" description="Cable 10: commanded tension below cable.tension_min during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[10].saturated" valueReference="113" description="Cable 10: commanded tension above cable.tension_max during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[11].tension" valueReference="114" description="Tension cable 11 carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable&apos;s with drives (winch.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[11].tension_cmd" valueReference="115" description="Tension of cable 11 commanded by the sliding-mode controller" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[11].length" valueReference="116" description="Length of cable 11 (over the pulley for cables 7-12)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[11].length_rate" valueReference="117" description="Pay-out rate of cable 11" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable[11].slack" valueReference="118" description="Cable 11: commanded tension below cable.tension_min during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[11].saturated" valueReference="119" description="Cable 11: commanded tension above cable.tension_max during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[12].tension" valueReference="120" description="Tension cable 12 carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable&apos;s with drives (winch.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[12].tension_cmd" valueReference="121" description="Tension of cable 12 commanded by the sliding-mode controller" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable[12].length" valueReference="122" description="Length of cable 12 (over the pulley for cables 7-12)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[12].length_rate" valueReference="123" description="Pay-out rate of cable 12" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable[12].slack" valueReference="124" description="Cable 12: commanded tension below cable.tension_min during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="cable[12].saturated" valueReference="125" description="Cable 12: commanded tension above cable.tension_max during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="spreader.x" valueReference="126" description="spreader x relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.y" valueReference="127" description="spreader y relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.z" valueReference="128" description="spreader z relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.roll" valueReference="129" description="spreader roll relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.pitch" valueReference="130" description="spreader pitch relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.yaw" valueReference="131" description="spreader yaw relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.v_x" valueReference="132" description="Rate of spreader.x relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.v_y" valueReference="133" description="Rate of spreader.y relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.v_z" valueReference="134" description="Rate of spreader.z relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.roll_rate" valueReference="135" description="Rate of spreader.roll relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.pitch_rate" valueReference="136" description="Rate of spreader.pitch relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.yaw_rate" valueReference="137" description="Rate of spreader.yaw relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="effector.x" valueReference="138" description="effector x relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="effector.y" valueReference="139" description="effector y relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="effector.z" valueReference="140" description="effector z relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="effector.roll" valueReference="141" description="effector roll relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="effector.pitch" valueReference="142" description="effector pitch relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="effector.yaw" valueReference="143" description="effector yaw relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="effector.v_x" valueReference="144" description="Rate of effector.x relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="effector.v_y" valueReference="145" description="Rate of effector.y relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="effector.v_z" valueReference="146" description="Rate of effector.z relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="effector.roll_rate" valueReference="147" description="Rate of effector.roll relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="effector.pitch_rate" valueReference="148" description="Rate of effector.pitch relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="effector.yaw_rate" valueReference="149" description="Rate of effector.yaw relative to the rotator, in A" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="effector.north" valueReference="150" description="End-effector origin O_C, north coordinate in the inertial frame N" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="effector.east" valueReference="151" description="End-effector origin O_C, east coordinate in the inertial frame N" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="effector.down" valueReference="152" description="End-effector origin O_C, down coordinate in the inertial frame N" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.force.north" valueReference="153" description="Cables&apos; force on the rotator (ship), north component in N" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.force.east" valueReference="154" description="Cables&apos; force on the rotator (ship), east component in N" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.force.down" valueReference="155" description="Cables&apos; force on the rotator (ship), down component in N" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.moment.north" valueReference="156" description="Cables&apos; moment on the rotator about O_A, north component in N" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.moment.east" valueReference="157" description="Cables&apos; moment on the rotator about O_A, east component in N" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.moment.down" valueReference="158" description="Cables&apos; moment on the rotator about O_A, down component in N" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="control.error_norm" valueReference="159" description="Norm of the tracking error x - x_d (m and rad mixed)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="control.surface_norm" valueReference="160" description="Norm of the control law&apos;s signal: the sliding surface s (Eq. 27) for each law of control.law" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="control.slack_count" valueReference="161" description="Controller evaluations in the last step whose command was below cable.tension_min, summed over cables" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="control.saturated_count" valueReference="162" description="Controller evaluations in the last step whose command was above cable.tension_max, summed over cables" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="control.tension_margin_low" valueReference="163" description="Least commanded tension minus cable.tension_min over the cables (negative: a cable was asked to push)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="control.tension_margin_high" valueReference="164" description="Least cable.tension_max minus commanded tension over the cables (negative: a winch was asked for more than it has)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="control.allocation_active" valueReference="165" description="The feasible allocation&apos;s tension bounds bound at a controller evaluation of the last step: the wrench is met in the weighted least-squares sense, not exactly" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="control.allocation_count" valueReference="166" description="Controller evaluations in the last step where the feasible allocation&apos;s bounds bound" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="control.residual_effector_force" valueReference="167" description="Norm of the end-effector force rows of the wrench residual J T - w of the applied tensions (first priority)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="control.residual_effector_moment" valueReference="168" description="Norm of the end-effector moment rows of the wrench residual J T - w of the applied tensions (first priority)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="control.residual_spreader_position" valueReference="169" description="Norm of the spreader force rows of the wrench residual J T - w of the applied tensions (second priority)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="control.residual_spreader_attitude" valueReference="170" description="Norm of the spreader moment rows of the wrench residual J T - w of the applied tensions (third priority)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.mass" valueReference="171" description="Mass of the upper spreader B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="100" unit="kg" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="effector.mass" valueReference="172" description="Mass of the end-effector C with its load (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="500" unit="kg" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.inertia[1]" valueReference="173" description="Principal moment of inertia 1 of B about its body axes" causality="parameter" variability="fixed" initial="exact">
      <Real start="33.67" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.inertia[2]" valueReference="174" description="Principal moment of inertia 2 of B about its body axes" causality="parameter" variability="fixed" initial="exact">
      <Real start="8.66" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spreader.inertia[3]" valueReference="175" description="Principal moment of inertia 3 of B about its body axes" causality="parameter" variability="fixed" initial="exact">
      <Real start="41.66" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="effector.inertia[1]" valueReference="176" description="Principal moment of inertia 1 of C about its body axes" causality="parameter" variability="fixed" initial="exact">
      <Real start="1550" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="effector.inertia[2]" valueReference="177" description="Principal moment of inertia 2 of C about its body axes" causality="parameter" variability="fixed" initial="exact">
      <Real start="180" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="effector.inertia[3]" valueReference="178" description="Principal moment of inertia 3 of C about its body axes" causality="parameter" variability="fixed" initial="exact">
      <Real start="1727" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[1].x" valueReference="179" description="Rotator attachment point A_1 of cable 1, x in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[1].y" valueReference="180" description="Rotator attachment point A_1 of cable 1, y in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.6" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[1].z" valueReference="181" description="Rotator attachment point A_1 of cable 1, z in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[2].x" valueReference="182" description="Rotator attachment point A_2 of cable 2, x in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[2].y" valueReference="183" description="Rotator attachment point A_2 of cable 2, y in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.6" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[2].z" valueReference="184" description="Rotator attachment point A_2 of cable 2, z in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[3].x" valueReference="185" description="Rotator attachment point A_3 of cable 3, x in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-3.1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[3].y" valueReference="186" description="Rotator attachment point A_3 of cable 3, y in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.8" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[3].z" valueReference="187" description="Rotator attachment point A_3 of cable 3, z in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[4].x" valueReference="188" description="Rotator attachment point A_4 of cable 4, x in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-3.1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[4].y" valueReference="189" description="Rotator attachment point A_4 of cable 4, y in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.8" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[4].z" valueReference="190" description="Rotator attachment point A_4 of cable 4, z in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[5].x" valueReference="191" description="Rotator attachment point A_5 of cable 5, x in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[5].y" valueReference="192" description="Rotator attachment point A_5 of cable 5, y in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.8" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[5].z" valueReference="193" description="Rotator attachment point A_5 of cable 5, z in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[6].x" valueReference="194" description="Rotator attachment point A_6 of cable 6, x in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[6].y" valueReference="195" description="Rotator attachment point A_6 of cable 6, y in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.8" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[6].z" valueReference="196" description="Rotator attachment point A_6 of cable 6, z in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[7].x" valueReference="197" description="Rotator attachment point A_7 of cable 7, x in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[7].y" valueReference="198" description="Rotator attachment point A_7 of cable 7, y in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[7].z" valueReference="199" description="Rotator attachment point A_7 of cable 7, z in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[8].x" valueReference="200" description="Rotator attachment point A_8 of cable 8, x in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[8].y" valueReference="201" description="Rotator attachment point A_8 of cable 8, y in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[8].z" valueReference="202" description="Rotator attachment point A_8 of cable 8, z in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[9].x" valueReference="203" description="Rotator attachment point A_9 of cable 9, x in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[9].y" valueReference="204" description="Rotator attachment point A_9 of cable 9, y in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[9].z" valueReference="205" description="Rotator attachment point A_9 of cable 9, z in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[10].x" valueReference="206" description="Rotator attachment point A_10 of cable 10, x in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[10].y" valueReference="207" description="Rotator attachment point A_10 of cable 10, y in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[10].z" valueReference="208" description="Rotator attachment point A_10 of cable 10, z in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[11].x" valueReference="209" description="Rotator attachment point A_11 of cable 11, x in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[11].y" valueReference="210" description="Rotator attachment point A_11 of cable 11, y in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[11].z" valueReference="211" description="Rotator attachment point A_11 of cable 11, z in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[12].x" valueReference="212" description="Rotator attachment point A_12 of cable 12, x in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[12].y" valueReference="213" description="Rotator attachment point A_12 of cable 12, y in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.rotator[12].z" valueReference="214" description="Rotator attachment point A_12 of cable 12, z in A (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[1].x" valueReference="215" description="Spreader attachment point B_1 of cable 1, x in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[1].y" valueReference="216" description="Spreader attachment point B_1 of cable 1, y in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[1].z" valueReference="217" description="Spreader attachment point B_1 of cable 1, z in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[2].x" valueReference="218" description="Spreader attachment point B_2 of cable 2, x in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[2].y" valueReference="219" description="Spreader attachment point B_2 of cable 2, y in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[2].z" valueReference="220" description="Spreader attachment point B_2 of cable 2, z in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[3].x" valueReference="221" description="Spreader attachment point B_3 of cable 3, x in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[3].y" valueReference="222" description="Spreader attachment point B_3 of cable 3, y in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[3].z" valueReference="223" description="Spreader attachment point B_3 of cable 3, z in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[4].x" valueReference="224" description="Spreader attachment point B_4 of cable 4, x in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[4].y" valueReference="225" description="Spreader attachment point B_4 of cable 4, y in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[4].z" valueReference="226" description="Spreader attachment point B_4 of cable 4, z in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[5].x" valueReference="227" description="Spreader attachment point B_5 of cable 5, x in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[5].y" valueReference="228" description="Spreader attachment point B_5 of cable 5, y in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[5].z" valueReference="229" description="Spreader attachment point B_5 of cable 5, z in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[6].x" valueReference="230" description="Spreader attachment point B_6 of cable 6, x in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[6].y" valueReference="231" description="Spreader attachment point B_6 of cable 6, y in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[6].z" valueReference="232" description="Spreader attachment point B_6 of cable 6, z in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[7].x" valueReference="233" description="Spreader attachment point B_7 of cable 7, x in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[7].y" valueReference="234" description="Spreader attachment point B_7 of cable 7, y in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[7].z" valueReference="235" description="Spreader attachment point B_7 of cable 7, z in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[8].x" valueReference="236" description="Spreader attachment point B_8 of cable 8, x in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[8].y" valueReference="237" description="Spreader attachment point B_8 of cable 8, y in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[8].z" valueReference="238" description="Spreader attachment point B_8 of cable 8, z in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[9].x" valueReference="239" description="Spreader attachment point B_9 of cable 9, x in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[9].y" valueReference="240" description="Spreader attachment point B_9 of cable 9, y in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[9].z" valueReference="241" description="Spreader attachment point B_9 of cable 9, z in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[10].x" valueReference="242" description="Spreader attachment point B_10 of cable 10, x in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[10].y" valueReference="243" description="Spreader attachment point B_10 of cable 10, y in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[10].z" valueReference="244" description="Spreader attachment point B_10 of cable 10, z in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[11].x" valueReference="245" description="Spreader attachment point B_11 of cable 11, x in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[11].y" valueReference="246" description="Spreader attachment point B_11 of cable 11, y in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[11].z" valueReference="247" description="Spreader attachment point B_11 of cable 11, z in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[12].x" valueReference="248" description="Spreader attachment point B_12 of cable 12, x in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[12].y" valueReference="249" description="Spreader attachment point B_12 of cable 12, y in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.spreader[12].z" valueReference="250" description="Spreader attachment point B_12 of cable 12, z in B (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[1].x" valueReference="251" description="End-effector pulley point C_1 (cable 7 runs over it), x in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.03" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[1].y" valueReference="252" description="End-effector pulley point C_1 (cable 7 runs over it), y in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.04" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[1].z" valueReference="253" description="End-effector pulley point C_1 (cable 7 runs over it), z in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[2].x" valueReference="254" description="End-effector pulley point C_2 (cable 8 runs over it), x in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.03" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[2].y" valueReference="255" description="End-effector pulley point C_2 (cable 8 runs over it), y in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.04" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[2].z" valueReference="256" description="End-effector pulley point C_2 (cable 8 runs over it), z in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[3].x" valueReference="257" description="End-effector pulley point C_3 (cable 9 runs over it), x in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.03" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[3].y" valueReference="258" description="End-effector pulley point C_3 (cable 9 runs over it), y in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.01" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[3].z" valueReference="259" description="End-effector pulley point C_3 (cable 9 runs over it), z in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[4].x" valueReference="260" description="End-effector pulley point C_4 (cable 10 runs over it), x in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.03" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[4].y" valueReference="261" description="End-effector pulley point C_4 (cable 10 runs over it), y in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.01" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[4].z" valueReference="262" description="End-effector pulley point C_4 (cable 10 runs over it), z in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[5].x" valueReference="263" description="End-effector pulley point C_5 (cable 11 runs over it), x in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.03" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[5].y" valueReference="264" description="End-effector pulley point C_5 (cable 11 runs over it), y in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.01" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[5].z" valueReference="265" description="End-effector pulley point C_5 (cable 11 runs over it), z in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[6].x" valueReference="266" description="End-effector pulley point C_6 (cable 12 runs over it), x in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.03" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[6].y" valueReference="267" description="End-effector pulley point C_6 (cable 12 runs over it), y in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.01" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor.effector[6].z" valueReference="268" description="End-effector pulley point C_6 (cable 12 runs over it), z in C (Table I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="control.lambda[1]" valueReference="269" description="Sliding surface slope Lambda_1 (Eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.lambda[2]" valueReference="270" description="Sliding surface slope Lambda_2 (Eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.lambda[3]" valueReference="271" description="Sliding surface slope Lambda_3 (Eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.lambda[4]" valueReference="272" description="Sliding surface slope Lambda_4 (Eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.lambda[5]" valueReference="273" description="Sliding surface slope Lambda_5 (Eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.lambda[6]" valueReference="274" description="Sliding surface slope Lambda_6 (Eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.lambda[7]" valueReference="275" description="Sliding surface slope Lambda_7 (Eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.lambda[8]" valueReference="276" description="Sliding surface slope Lambda_8 (Eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.lambda[9]" valueReference="277" description="Sliding surface slope Lambda_9 (Eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.lambda[10]" valueReference="278" description="Sliding surface slope Lambda_10 (Eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.lambda[11]" valueReference="279" description="Sliding surface slope Lambda_11 (Eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.lambda[12]" valueReference="280" description="Sliding surface slope Lambda_12 (Eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.eta[1]" valueReference="281" description="Reaching margin eta_1 (Eq. 31; an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.eta[2]" valueReference="282" description="Reaching margin eta_2 (Eq. 31; an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.eta[3]" valueReference="283" description="Reaching margin eta_3 (Eq. 31; an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.eta[4]" valueReference="284" description="Reaching margin eta_4 (Eq. 31; an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="rad/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.eta[5]" valueReference="285" description="Reaching margin eta_5 (Eq. 31; an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="rad/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.eta[6]" valueReference="286" description="Reaching margin eta_6 (Eq. 31; an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="rad/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.eta[7]" valueReference="287" description="Reaching margin eta_7 (Eq. 31; an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.eta[8]" valueReference="288" description="Reaching margin eta_8 (Eq. 31; an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.eta[9]" valueReference="289" description="Reaching margin eta_9 (Eq. 31; an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.eta[10]" valueReference="290" description="Reaching margin eta_10 (Eq. 31; an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="rad/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.eta[11]" valueReference="291" description="Reaching margin eta_11 (Eq. 31; an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="rad/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.eta[12]" valueReference="292" description="Reaching margin eta_12 (Eq. 31; an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="rad/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.k[1]" valueReference="293" description="Switching gain k_1 used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.k[2]" valueReference="294" description="Switching gain k_2 used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.k[3]" valueReference="295" description="Switching gain k_3 used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.k[4]" valueReference="296" description="Switching gain k_4 used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="rad/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.k[5]" valueReference="297" description="Switching gain k_5 used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="rad/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.k[6]" valueReference="298" description="Switching gain k_6 used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="rad/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.k[7]" valueReference="299" description="Switching gain k_7 used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.k[8]" valueReference="300" description="Switching gain k_8 used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.k[9]" valueReference="301" description="Switching gain k_9 used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.k[10]" valueReference="302" description="Switching gain k_10 used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="rad/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.k[11]" valueReference="303" description="Switching gain k_11 used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="rad/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.k[12]" valueReference="304" description="Switching gain k_12 used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="rad/s2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.auto_gains" valueReference="305" description="Derive the gains k_i from the sea bound (Eq. 31, 35) when true; use control.k otherwise" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="control.phi" valueReference="306" description="Boundary layer thickness Phi of sat(s/Phi) (Eq. 32; the paper gives none)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.switching" valueReference="307" description="Switching function: 0 = sat(s/Phi) boundary layer (Eq. 32), 1 = sgn(s) (Eq. 30, chatters)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="control.allocation" valueReference="308" description="How the wrench becomes tensions: 0 = exact, the paper&apos;s T = J^-1 w (the plant clips what leaves the limits); 1 = feasible (default), tensions within [cable.tension_min + control.allocation_margin, cable.tension_max - control.allocation_margin] closest to the wrench, end-effector rows first (exactly J^-1 w where that lies within)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="control.allocation_margin" valueReference="309" description="Margin the feasible allocation keeps from each tension limit" causality="parameter" variability="fixed" initial="exact">
      <Real start="10" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="control.allocation_weight_effector" valueReference="310" description="Weight of the feasible allocation on the squared wrench residual of the end-effector&apos;s six rows (first priority)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="control.allocation_weight_spreader_position" valueReference="311" description="Weight of the feasible allocation on the squared wrench residual of the spreader&apos;s force rows (its position; second priority)" causality="parameter" variability="fixed" initial="exact">
      <Real start="100"/>
    </ScalarVariable>
    <ScalarVariable name="control.allocation_weight_spreader_attitude" valueReference="312" description="Weight of the feasible allocation on the squared wrench residual of the spreader&apos;s moment rows (its attitude; second priority with its position, per unit of acceleration)" causality="parameter" variability="fixed" initial="exact">
      <Real start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="control.period" valueReference="313" description="Controller sample period; 0 = continuous (evaluated at every integrator stage)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.amplitude.north" valueReference="314" description="Design sea motion: amplitude of the rotator&apos;s north motion behind the disturbance bound (Eq. 35)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.amplitude.east" valueReference="315" description="Design sea motion: amplitude of the rotator&apos;s east motion behind the disturbance bound (Eq. 35)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.amplitude.down" valueReference="316" description="Design sea motion: amplitude of the rotator&apos;s down motion behind the disturbance bound (Eq. 35)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.amplitude.roll" valueReference="317" description="Design sea motion: amplitude of the rotator&apos;s roll motion behind the disturbance bound (Eq. 35)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.amplitude.pitch" valueReference="318" description="Design sea motion: amplitude of the rotator&apos;s pitch motion behind the disturbance bound (Eq. 35)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.amplitude.yaw" valueReference="319" description="Design sea motion: amplitude of the rotator&apos;s yaw motion behind the disturbance bound (Eq. 35)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.frequency.north" valueReference="320" description="Design sea motion: angular frequency of the rotator&apos;s north motion (Eq. 35)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.frequency.east" valueReference="321" description="Design sea motion: angular frequency of the rotator&apos;s east motion (Eq. 35)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.frequency.down" valueReference="322" description="Design sea motion: angular frequency of the rotator&apos;s down motion (Eq. 35)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5707963267948966" unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.frequency.roll" valueReference="323" description="Design sea motion: angular frequency of the rotator&apos;s roll motion (Eq. 35)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.frequency.pitch" valueReference="324" description="Design sea motion: angular frequency of the rotator&apos;s pitch motion (Eq. 35)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sea.frequency.yaw" valueReference="325" description="Design sea motion: angular frequency of the rotator&apos;s yaw motion (Eq. 35)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="cable.tension_min" valueReference="326" description="Lowest tension a cable holds; commands below it are clipped and flagged slack" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable.tension_max" valueReference="327" description="Highest tension a winch applies; commands above it are clipped and flagged saturated" causality="parameter" variability="fixed" initial="exact">
      <Real start="10000" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="328" description="Integrator: 0 = fixed-step RK4 (steps of solver.step), 1 = Bogacki-Shampine 3(2) with error control (default; with winch drives, winch.model = 1, the Rosenbrock-W method ROS34PW2, linearly implicit in the cables&apos; dashpots), 2 = Dormand-Prince 5(4) with error control" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="329" description="Local error allowed per step of the error-controlled methods, on each component of the inertial state (m, m/s, quaternion, rad/s); the host&apos;s fmi2SetupExperiment tolerance replaces the default" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="330" description="RK4: the fixed internal step (0 = 1 ms); error-controlled methods: the largest step (0 = no bound but the communication points and control samples). Each communication step is split into steps that end on it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_condition" valueReference="331" description="Largest accepted condition number of the structure matrix J at the initial state" causality="parameter" variability="fixed" initial="exact">
      <Real start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="332" description="Gravitational acceleration, +down in N" causality="parameter" variability="fixed" initial="exact">
      <Real start="9.81" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="initial.spreader.x" valueReference="333" description="Initial spreader x relative to the rotator, in A (at rest relative to A, or moving with the targets&apos; rates given for the start: docs/control.md, the start of a task&apos;s case)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="initial.spreader.y" valueReference="334" description="Initial spreader y relative to the rotator, in A (at rest relative to A, or moving with the targets&apos; rates given for the start: docs/control.md, the start of a task&apos;s case)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="initial.spreader.z" valueReference="335" description="Initial spreader z relative to the rotator, in A (at rest relative to A, or moving with the targets&apos; rates given for the start: docs/control.md, the start of a task&apos;s case)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="initial.spreader.roll" valueReference="336" description="Initial spreader roll relative to the rotator, in A (at rest relative to A, or moving with the targets&apos; rates given for the start: docs/control.md, the start of a task&apos;s case)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="initial.spreader.pitch" valueReference="337" description="Initial spreader pitch relative to the rotator, in A (at rest relative to A, or moving with the targets&apos; rates given for the start: docs/control.md, the start of a task&apos;s case)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="initial.spreader.yaw" valueReference="338" description="Initial spreader yaw relative to the rotator, in A (at rest relative to A, or moving with the targets&apos; rates given for the start: docs/control.md, the start of a task&apos;s case)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="initial.effector.x" valueReference="339" description="Initial effector x relative to the rotator, in A (at rest relative to A, or moving with the targets&apos; rates given for the start: docs/control.md, the start of a task&apos;s case)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="initial.effector.y" valueReference="340" description="Initial effector y relative to the rotator, in A (at rest relative to A, or moving with the targets&apos; rates given for the start: docs/control.md, the start of a task&apos;s case)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="initial.effector.z" valueReference="341" description="Initial effector z relative to the rotator, in A (at rest relative to A, or moving with the targets&apos; rates given for the start: docs/control.md, the start of a task&apos;s case)" causality="parameter" variability="fixed" initial="exact">
      <Real start="8" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="initial.effector.roll" valueReference="342" description="Initial effector roll relative to the rotator, in A (at rest relative to A, or moving with the targets&apos; rates given for the start: docs/control.md, the start of a task&apos;s case)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="initial.effector.pitch" valueReference="343" description="Initial effector pitch relative to the rotator, in A (at rest relative to A, or moving with the targets&apos; rates given for the start: docs/control.md, the start of a task&apos;s case)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="initial.effector.yaw" valueReference="344" description="Initial effector yaw relative to the rotator, in A (at rest relative to A, or moving with the targets&apos; rates given for the start: docs/control.md, the start of a task&apos;s case)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.derivatives" valueReference="345" description="Source of the rotator&apos;s rates and accelerations: 0 = the rate/acceleration inputs as given; 1 = fmi2SetRealInputDerivatives on the pose inputs; 2 = finite differences of the pose history; 3 = auto, per axis: inputs if the host set any rate/acceleration input of that axis, else input derivatives if set, else the pose history" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3" min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="rotator.window" valueReference="346" description="Window of the pose history&apos;s derivatives (rotator.derivatives = 2, or 3 without rate inputs): -1 (default; any negative value) = automatic, per axis from the last 128 communication points: 0 when the pose changes at every point, else 4 times the median spacing of the changes (of the pose for a record held piecewise constant, of its slope for one interpolated linearly; 0.04 s for a 10 ms record at 1 ms steps), at most 0.1 s; 0 = the quadratic through the last three communication points (exact for quadratic motion, no lag; spikes at the kinks of a linearly interpolated pose record); &gt; 0 = the least-squares quadratic over the poses of the last window seconds (at most 128 points), differentiated at the newest: smooths the kinks of a pose record sampled coarser than the step (use 2 to 5 of its sample intervals) at the cost of smoothing motion that changes within the window" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1" unit="s" min="-1" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="log.enabled" valueReference="347" description="Write the MCAP step log" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="log.path" valueReference="348" description="Step log file; empty = &lt;instanceName&gt;.mcap in the working directory" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="log.decimation" valueReference="349" description="Log every Nth communication step" causality="parameter" variability="fixed" initial="exact">
      <Integer start="20" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="log.compression" valueReference="350" description="Chunk compression of the step log: 0 = none (cheapest to write, about 1.1 kB per logged step), 1 = LZ4 (about a third smaller, about three times the logger&apos;s cost)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="log.scene_rate" valueReference="351" description="Rate of the /scene topic (3D view) in the step log" causality="parameter" variability="fixed" initial="exact">
      <Real start="30" unit="Hz" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="log.epoch" valueReference="352" description="Unix time (s) that simulation time 0 maps to in the log; 0 = the wall-clock time at instantiation" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="cable[1].stretch" valueReference="353" description="Stretch of cable 1: its geometric length minus its payout (0 for rigid cables, cable.model = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[1].carries" valueReference="354" description="Cable 1 is taut and carries tension (an elastic cable longer than its payout)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[1].payout" valueReference="355" description="Payout of winch 1: the cable&apos;s unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[1].length)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[1].speed" valueReference="356" description="Line speed of winch 1, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[1].length_rate)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch[1].torque" valueReference="357" description="Motor torque of winch 1 at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[1].power" valueReference="358" description="Mechanical power of winch 1: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[1].tension x cable[1].length_rate)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch[1].limit" valueReference="359" description="Limits of winch 1 that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cable[2].stretch" valueReference="360" description="Stretch of cable 2: its geometric length minus its payout (0 for rigid cables, cable.model = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[2].carries" valueReference="361" description="Cable 2 is taut and carries tension (an elastic cable longer than its payout)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[2].payout" valueReference="362" description="Payout of winch 2: the cable&apos;s unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[2].length)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[2].speed" valueReference="363" description="Line speed of winch 2, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[2].length_rate)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch[2].torque" valueReference="364" description="Motor torque of winch 2 at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[2].power" valueReference="365" description="Mechanical power of winch 2: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[2].tension x cable[2].length_rate)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch[2].limit" valueReference="366" description="Limits of winch 2 that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cable[3].stretch" valueReference="367" description="Stretch of cable 3: its geometric length minus its payout (0 for rigid cables, cable.model = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[3].carries" valueReference="368" description="Cable 3 is taut and carries tension (an elastic cable longer than its payout)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[3].payout" valueReference="369" description="Payout of winch 3: the cable&apos;s unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[3].length)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[3].speed" valueReference="370" description="Line speed of winch 3, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[3].length_rate)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch[3].torque" valueReference="371" description="Motor torque of winch 3 at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[3].power" valueReference="372" description="Mechanical power of winch 3: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[3].tension x cable[3].length_rate)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch[3].limit" valueReference="373" description="Limits of winch 3 that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cable[4].stretch" valueReference="374" description="Stretch of cable 4: its geometric length minus its payout (0 for rigid cables, cable.model = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[4].carries" valueReference="375" description="Cable 4 is taut and carries tension (an elastic cable longer than its payout)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[4].payout" valueReference="376" description="Payout of winch 4: the cable&apos;s unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[4].length)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[4].speed" valueReference="377" description="Line speed of winch 4, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[4].length_rate)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch[4].torque" valueReference="378" description="Motor torque of winch 4 at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[4].power" valueReference="379" description="Mechanical power of winch 4: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[4].tension x cable[4].length_rate)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch[4].limit" valueReference="380" description="Limits of winch 4 that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cable[5].stretch" valueReference="381" description="Stretch of cable 5: its geometric length minus its payout (0 for rigid cables, cable.model = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[5].carries" valueReference="382" description="Cable 5 is taut and carries tension (an elastic cable longer than its payout)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[5].payout" valueReference="383" description="Payout of winch 5: the cable&apos;s unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[5].length)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[5].speed" valueReference="384" description="Line speed of winch 5, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[5].length_rate)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch[5].torque" valueReference="385" description="Motor torque of winch 5 at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[5].power" valueReference="386" description="Mechanical power of winch 5: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[5].tension x cable[5].length_rate)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch[5].limit" valueReference="387" description="Limits of winch 5 that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cable[6].stretch" valueReference="388" description="Stretch of cable 6: its geometric length minus its payout (0 for rigid cables, cable.model = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[6].carries" valueReference="389" description="Cable 6 is taut and carries tension (an elastic cable longer than its payout)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[6].payout" valueReference="390" description="Payout of winch 6: the cable&apos;s unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[6].length)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[6].speed" valueReference="391" description="Line speed of winch 6, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[6].length_rate)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch[6].torque" valueReference="392" description="Motor torque of winch 6 at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[6].power" valueReference="393" description="Mechanical power of winch 6: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[6].tension x cable[6].length_rate)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch[6].limit" valueReference="394" description="Limits of winch 6 that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cable[7].stretch" valueReference="395" description="Stretch of cable 7: its geometric length minus its payout (0 for rigid cables, cable.model = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[7].carries" valueReference="396" description="Cable 7 is taut and carries tension (an elastic cable longer than its payout)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[7].payout" valueReference="397" description="Payout of winch 7: the cable&apos;s unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[7].length)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[7].speed" valueReference="398" description="Line speed of winch 7, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[7].length_rate)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch[7].torque" valueReference="399" description="Motor torque of winch 7 at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[7].power" valueReference="400" description="Mechanical power of winch 7: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[7].tension x cable[7].length_rate)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch[7].limit" valueReference="401" description="Limits of winch 7 that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cable[8].stretch" valueReference="402" description="Stretch of cable 8: its geometric length minus its payout (0 for rigid cables, cable.model = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[8].carries" valueReference="403" description="Cable 8 is taut and carries tension (an elastic cable longer than its payout)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[8].payout" valueReference="404" description="Payout of winch 8: the cable&apos;s unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[8].length)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[8].speed" valueReference="405" description="Line speed of winch 8, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[8].length_rate)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch[8].torque" valueReference="406" description="Motor torque of winch 8 at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[8].power" valueReference="407" description="Mechanical power of winch 8: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[8].tension x cable[8].length_rate)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch[8].limit" valueReference="408" description="Limits of winch 8 that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cable[9].stretch" valueReference="409" description="Stretch of cable 9: its geometric length minus its payout (0 for rigid cables, cable.model = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[9].carries" valueReference="410" description="Cable 9 is taut and carries tension (an elastic cable longer than its payout)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[9].payout" valueReference="411" description="Payout of winch 9: the cable&apos;s unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[9].length)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[9].speed" valueReference="412" description="Line speed of winch 9, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[9].length_rate)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch[9].torque" valueReference="413" description="Motor torque of winch 9 at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[9].power" valueReference="414" description="Mechanical power of winch 9: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[9].tension x cable[9].length_rate)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch[9].limit" valueReference="415" description="Limits of winch 9 that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cable[10].stretch" valueReference="416" description="Stretch of cable 10: its geometric length minus its payout (0 for rigid cables, cable.model = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[10].carries" valueReference="417" description="Cable 10 is taut and carries tension (an elastic cable longer than its payout)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[10].payout" valueReference="418" description="Payout of winch 10: the cable&apos;s unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[10].length)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[10].speed" valueReference="419" description="Line speed of winch 10, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[10].length_rate)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch[10].torque" valueReference="420" description="Motor torque of winch 10 at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[10].power" valueReference="421" description="Mechanical power of winch 10: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[10].tension x cable[10].length_rate)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch[10].limit" valueReference="422" description="Limits of winch 10 that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cable[11].stretch" valueReference="423" description="Stretch of cable 11: its geometric length minus its payout (0 for rigid cables, cable.model = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[11].carries" valueReference="424" description="Cable 11 is taut and carries tension (an elastic cable longer than its payout)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[11].payout" valueReference="425" description="Payout of winch 11: the cable&apos;s unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[11].length)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[11].speed" valueReference="426" description="Line speed of winch 11, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[11].length_rate)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch[11].torque" valueReference="427" description="Motor torque of winch 11 at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[11].power" valueReference="428" description="Mechanical power of winch 11: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[11].tension x cable[11].length_rate)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch[11].limit" valueReference="429" description="Limits of winch 11 that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cable[12].stretch" valueReference="430" description="Stretch of cable 12: its geometric length minus its payout (0 for rigid cables, cable.model = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable[12].carries" valueReference="431" description="Cable 12 is taut and carries tension (an elastic cable longer than its payout)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[12].payout" valueReference="432" description="Payout of winch 12: the cable&apos;s unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[12].length)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[12].speed" valueReference="433" description="Line speed of winch 12, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[12].length_rate)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch[12].torque" valueReference="434" description="Motor torque of winch 12 at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[12].power" valueReference="435" description="Mechanical power of winch 12: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[12].tension x cable[12].length_rate)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch[12].limit" valueReference="436" description="Limits of winch 12 that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="winch.power_total" valueReference="437" description="Sum of the twelve winches&apos; mechanical powers (winch.model = 1; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="winch.energy" valueReference="438" description="Energy the winch motors delivered since the start: the integral of each winch&apos;s positive power (winch.model = 1; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="winch.energy_regenerated" valueReference="439" description="Energy the winch motors took back since the start: the integral of each winch&apos;s negative power (winch.model = 1; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="winch.limit_time" valueReference="440" description="Time since the start with any winch drive at its torque, line speed or power limit, an overrun by the load included (winch.model = 1; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="control.law" valueReference="441" description="Control law: 0 = sliding_mode (default), the paper&apos;s sliding-mode law (Sec. 3, Eq. 33): -K sat(s/Phi) on the sliding surface s (Eq. 27), which is its signal, and no memory; 1 = super_twisting, super-twisting second-order sliding mode (Levant 1993) on the same signal s: -k1 |s|^(1/2) sgn(s) + v with the integrator v_dot = -k2 sgn(s) as its memory, linear within |s| &lt; control.super_twisting.phi, gains control.super_twisting.k1 and k2 or, with control.auto_gains, from the design sea motion (docs/control.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k1[1]" valueReference="442" description="Super-twisting gain k1_1 of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k1[2]" valueReference="443" description="Super-twisting gain k1_2 of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k1[3]" valueReference="444" description="Super-twisting gain k1_3 of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k1[4]" valueReference="445" description="Super-twisting gain k1_4 of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k1[5]" valueReference="446" description="Super-twisting gain k1_5 of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k1[6]" valueReference="447" description="Super-twisting gain k1_6 of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k1[7]" valueReference="448" description="Super-twisting gain k1_7 of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k1[8]" valueReference="449" description="Super-twisting gain k1_8 of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k1[9]" valueReference="450" description="Super-twisting gain k1_9 of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k1[10]" valueReference="451" description="Super-twisting gain k1_10 of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k1[11]" valueReference="452" description="Super-twisting gain k1_11 of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k1[12]" valueReference="453" description="Super-twisting gain k1_12 of -k1 |s|^(1/2) sgn(s), used when control.auto_gains is false (sqrt of the unit of s, per s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k2[1]" valueReference="454" description="Super-twisting gain k2_1 of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.5" unit="m/s3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k2[2]" valueReference="455" description="Super-twisting gain k2_2 of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.5" unit="m/s3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k2[3]" valueReference="456" description="Super-twisting gain k2_3 of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.5" unit="m/s3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k2[4]" valueReference="457" description="Super-twisting gain k2_4 of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.5" unit="rad/s3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k2[5]" valueReference="458" description="Super-twisting gain k2_5 of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.5" unit="rad/s3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k2[6]" valueReference="459" description="Super-twisting gain k2_6 of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.5" unit="rad/s3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k2[7]" valueReference="460" description="Super-twisting gain k2_7 of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.5" unit="m/s3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k2[8]" valueReference="461" description="Super-twisting gain k2_8 of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.5" unit="m/s3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k2[9]" valueReference="462" description="Super-twisting gain k2_9 of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.5" unit="m/s3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k2[10]" valueReference="463" description="Super-twisting gain k2_10 of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.5" unit="rad/s3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k2[11]" valueReference="464" description="Super-twisting gain k2_11 of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.5" unit="rad/s3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.k2[12]" valueReference="465" description="Super-twisting gain k2_12 of the integrator v_dot = -k2 sgn(s), used when control.auto_gains is false (a rate of an acceleration of its coordinate)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.5" unit="rad/s3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.phi" valueReference="466" description="Super-twisting boundary layer: within |s| &lt; phi the law is linear in s (a PI law on s), continuous at |s| = phi; in the units of s (m/s, rad/s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.super_twisting.margin" valueReference="467" description="Super-twisting with control.auto_gains: the margin added to the bound L of the disturbance&apos;s rate of each row (m/s3 or rad/s3), k1 = 1.5 sqrt(L), k2 = 1.1 L" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.spreader_lean_x" valueReference="468" description="The spreader&apos;s lean along x: its set point moves sideways by this fraction of 2 L f_x / |f_z| (L the height between the spreader&apos;s and the end-effector&apos;s set points, f the cables&apos; force that holds the end-effector at its set point), so that the pulley cables can pull the end-effector the way the rotator&apos;s tilt and accelerations ask (docs/control.md, the crane top); 0 = no lean" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.spreader_lean_y" valueReference="469" description="The spreader&apos;s lean along y: its set point moves sideways by this fraction of 2 L f_y / |f_z| (L the height between the spreader&apos;s and the end-effector&apos;s set points, f the cables&apos; force that holds the end-effector at its set point), so that the pulley cables can pull the end-effector the way the rotator&apos;s tilt and accelerations ask (docs/control.md, the crane top); 0 = no lean" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="cable.model" valueReference="470" description="What a cable is: 0 = rigid and massless, the paper&apos;s (default); 1 = elastic, an axial spring-dashpot of cable.ea with cable.damping_ratio, slack when shorter than its payout. With winch.model = 0 an elastic cable carries the commanded tension at once and its stretch is an output" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="cable.ea" valueReference="471" description="Axial stiffness EA of the wire, the same on all 12 cables (for steel wire rope about 4.0e10 N/m2 times the diameter squared: 2.6 MN for 8 mm, 23 MN for 24 mm). No default: 0 = not given, refused when cable.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="N" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="cable.damping_ratio" valueReference="472" description="Axial damping of each cable as a ratio of the critical damping 2 sqrt(k m) of its stiffness k = EA / payout with the mass m = T / g its tension carries at the start (default 0.5, the OSP lars winch model&apos;s wire damping)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch.model" valueReference="473" description="What drives the cables: 0 = ideal winches, any tension at once (default); 1 = drum drives with inertia, friction, a torque lag and torque, speed and power limits, through elastic cables (needs cable.model = 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="winch.drum_radius" valueReference="474" description="Drum radius r (payout rate = -r w, w positive hauling in). No default: 0 = not given, refused when winch.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch.inertia" valueReference="475" description="Drum inertia J with the motor and gear reflected to the drum. No default: 0 = not given, refused when winch.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch.bandwidth" valueReference="476" description="Bandwidth of the motor torque&apos;s first-order lag behind its command. No default: 0 = not given, refused when winch.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="Hz" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch.torque_max" valueReference="477" description="Motor torque limit at the drum; the law&apos;s tensions are held below torque_max / r. No default: 0 = not given, refused when winch.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="N.m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch.speed_max" valueReference="478" description="Line speed limit r |w|, held by the drive&apos;s speed governor. No default: 0 = not given, refused when winch.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch.power_max" valueReference="479" description="Motor power limit |tau w| at the drum. No default: 0 = not given, refused when winch.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="W" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch.friction" valueReference="480" description="Viscous friction b of the drum, torque b w against its speed (default 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="N.m.s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch.tension_gain" valueReference="481" description="K_p of the drive&apos;s tension loop: torque r K_p (T_d - T) (0 = the default, per cable: max(1, (w_t / w_n)^2 - 1) with the drum-cable mode w_n = sqrt(EA r^2 / (l J)) and w_t = max(sqrt(2) w_n, 2 pi winch.bandwidth / 4); docs/model.md)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch.tension_integral" valueReference="482" description="K_i of the drive&apos;s tension loop: torque r K_i integral(T_d - T), frozen while a limit holds (0 = the default, per cable: w_t / 200)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch.speed_gain" valueReference="483" description="k_w of the drive: torque J k_w (w_f - w) toward the drum speed w_f that keeps the stretch (0 = the default, per cable: 1.4 w_n sqrt(1 + K_p), a damping ratio of 0.7)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="1/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="log.live" valueReference="484" description="Serve the live view: a Foxglove WebSocket server (foxglove.sdk.v1) with the step log&apos;s topics, from fmi2ExitInitializationMode to fmi2FreeInstance (docs/live.md)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="log.live_port" valueReference="485" description="Port of the live view; 0 = a free port (log.live_port_bound reads it)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="8765" min="0" max="65535"/>
    </ScalarVariable>
    <ScalarVariable name="log.live_address" valueReference="486" description="Address the live view binds; the default is loopback only (another address is warned about once)" causality="parameter" variability="fixed" initial="exact">
      <String start="127.0.0.1"/>
    </ScalarVariable>
    <ScalarVariable name="log.live_rate" valueReference="487" description="The most live-view messages per topic per second of wall-clock time (the newest state wins; /log is never throttled)" causality="parameter" variability="fixed" initial="exact">
      <Real start="30" unit="Hz" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="log.live_port_bound" valueReference="488" description="The port the live view listens on; 0 while it does not run" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="deck.x" valueReference="489" description="The receiving deck&apos;s landing point, x coordinate in A (read when deck.connected)" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="deck.y" valueReference="490" description="The receiving deck&apos;s landing point, y coordinate in A (read when deck.connected)" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="deck.z" valueReference="491" description="The receiving deck&apos;s landing point, z coordinate in A (read when deck.connected)" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="deck.roll" valueReference="492" description="The receiving deck&apos;s roll angle in A (zyx Euler angles of ^A R_D, the deck frame in ship axes, z down; read when deck.connected)" causality="input" variability="continuous">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="deck.pitch" valueReference="493" description="The receiving deck&apos;s pitch angle in A (zyx Euler angles of ^A R_D, the deck frame in ship axes, z down; read when deck.connected)" causality="input" variability="continuous">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="deck.yaw" valueReference="494" description="The receiving deck&apos;s yaw angle in A (zyx Euler angles of ^A R_D, the deck frame in ship axes, z down; read when deck.connected)" causality="input" variability="continuous">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="deck.v_x" valueReference="495" description="Rate of deck.x in A (the robot extrapolates the deck with it between communication points)" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="deck.v_y" valueReference="496" description="Rate of deck.y in A (the robot extrapolates the deck with it between communication points)" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="deck.v_z" valueReference="497" description="Rate of deck.z in A (the robot extrapolates the deck with it between communication points)" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="deck.roll_rate" valueReference="498" description="Rate of deck.roll in A (the robot extrapolates the deck with it between communication points)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="deck.pitch_rate" valueReference="499" description="Rate of deck.pitch in A (the robot extrapolates the deck with it between communication points)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="deck.yaw_rate" valueReference="500" description="Rate of deck.yaw in A (the robot extrapolates the deck with it between communication points)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="deck.a_x" valueReference="501" description="Acceleration of deck.x in A (0 by default: the deck is then held to first order between communication points, and a box resting on it slips by a_d h^2 / 2 at each; docs/model.md)" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="deck.a_y" valueReference="502" description="Acceleration of deck.y in A (0 by default: the deck is then held to first order between communication points, and a box resting on it slips by a_d h^2 / 2 at each; docs/model.md)" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="deck.a_z" valueReference="503" description="Acceleration of deck.z in A (0 by default: the deck is then held to first order between communication points, and a box resting on it slips by a_d h^2 / 2 at each; docs/model.md)" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="deck.roll_acc" valueReference="504" description="Acceleration of deck.roll in A (0 by default: the deck is then held to first order between communication points, and a box resting on it slips by a_d h^2 / 2 at each; docs/model.md)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="deck.pitch_acc" valueReference="505" description="Acceleration of deck.pitch in A (0 by default: the deck is then held to first order between communication points, and a box resting on it slips by a_d h^2 / 2 at each; docs/model.md)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="deck.yaw_acc" valueReference="506" description="Acceleration of deck.yaw in A (0 by default: the deck is then held to first order between communication points, and a box resting on it slips by a_d h^2 / 2 at each; docs/model.md)" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="control.governor_active" valueReference="507" description="The reference governor (control.governor = 1) shapes the set point the law tracks: it differs from the targets given, or a bound shaped it at the last governor sample" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="control.governor_reason" valueReference="508" description="What shaped the governed set point at the last governor sample, bits as winch[i].limit: 1 torque (the drives&apos; holding torque), 2 line speed, 4 power, 8 reach (the cables&apos; tension limits), 16 geometry (the end-effector&apos;s cables near singular); 0 = nothing" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="control.governor_offset.x" valueReference="509" description="The governed end-effector set point&apos;s x less the target&apos;s, in A (0 while the governor is off or idle)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="control.governor_offset.y" valueReference="510" description="The governed end-effector set point&apos;s y less the target&apos;s, in A (0 while the governor is off or idle)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="control.governor_offset.z" valueReference="511" description="The governed end-effector set point&apos;s z less the target&apos;s, in A (0 while the governor is off or idle)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="control.governor_offset.roll" valueReference="512" description="The governed end-effector set point&apos;s roll less the target&apos;s, in A (0 while the governor is off or idle)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="control.governor_offset.pitch" valueReference="513" description="The governed end-effector set point&apos;s pitch less the target&apos;s, in A (0 while the governor is off or idle)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="control.governor_offset.yaw" valueReference="514" description="The governed end-effector set point&apos;s yaw less the target&apos;s, in A (0 while the governor is off or idle)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="contact.corner[1].force" valueReference="515" description="Normal force of the deck on bottom corner 1 of the load&apos;s box (1 +x+y, 2 -x+y, 3 -x-y, 4 +x-y in C; never negative; contact.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.corner[2].force" valueReference="516" description="Normal force of the deck on bottom corner 2 of the load&apos;s box (1 +x+y, 2 -x+y, 3 -x-y, 4 +x-y in C; never negative; contact.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.corner[3].force" valueReference="517" description="Normal force of the deck on bottom corner 3 of the load&apos;s box (1 +x+y, 2 -x+y, 3 -x-y, 4 +x-y in C; never negative; contact.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.corner[4].force" valueReference="518" description="Normal force of the deck on bottom corner 4 of the load&apos;s box (1 +x+y, 2 -x+y, 3 -x-y, 4 +x-y in C; never negative; contact.model = 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.force.north" valueReference="519" description="The load&apos;s force on the receiving deck (normal forces and friction summed over the corners; the deck&apos;s force on the end-effector is its opposite), north component in N" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.force.east" valueReference="520" description="The load&apos;s force on the receiving deck (normal forces and friction summed over the corners; the deck&apos;s force on the end-effector is its opposite), east component in N" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.force.down" valueReference="521" description="The load&apos;s force on the receiving deck (normal forces and friction summed over the corners; the deck&apos;s force on the end-effector is its opposite), down component in N" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.state" valueReference="522" description="Contact of the load with the deck: 0 clear, 1 touching (a corner at or below the deck, or one less than 0.2 s ago), 2 seated (all four corners touching for 0.5 s without a break, and not fewer than four for 0.2 s since)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="contact.impact_speed" valueReference="523" description="Relative normal speed of the load&apos;s box towards the deck at its first contact (the fastest closing corner at the end of the first solver step that touches; 0 before it, or when no corner was closing then)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="contact.rehits" valueReference="524" description="Re-hits: clear (no corner touching for 0.2 s) to touching again after the load was first seated" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="contact.slip" valueReference="525" description="Mean travel of the bottom corners&apos; stick points over the deck while seated: how far the box slid, not the friction springs&apos; stretch" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="control.governor" valueReference="526" description="Reference governor: 0 = off (default; the law tracks the targets as given), 1 = on: the set point the law tracks is shaped so that the wrench following it needs stays within the cables&apos; reach and the drives&apos; band over control.governor_horizon, giving up the end-effector&apos;s yaw first, then its lateral position, and never its height above a connected deck (docs/control.md, the governor)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="control.governor_horizon" valueReference="527" description="How far ahead the governor checks that the drives&apos; band stays reachable, and the time constant over which it brings a shaped set point back to the targets (default 2 s: a quarter of the shortest wave period of the study&apos;s hard cells)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2" unit="s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.setdown_ramp" valueReference="528" description="With contact.model = 1: the time over which, on touchdown, the demanded vertical force on the end-effector goes from the law&apos;s to the hold-down force (a smoothstep; default 2 s; docs/control.md, set-down)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2" unit="s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.setdown_margin" valueReference="529" description="With contact.model = 1: the hold-down tension of the end-effector&apos;s six pulley cables once set down, above the lowest the allocation keeps (cable.tension_min + control.allocation_margin, feasible; cable.tension_min, exact); the deck carries the rest of the weight (default 100 N; docs/control.md, set-down)" causality="parameter" variability="fixed" initial="exact">
      <Real start="100" unit="N" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="deck.connected" valueReference="530" description="A receiving deck is connected to the inputs deck.* (its pose and rates in A); false (default): nothing reads them" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="contact.model" valueReference="531" description="Contact of the load with the receiving deck: 0 = none (default: the load passes through the deck); 1 = deck: a box fixed to the end-effector (contact.box.*) whose four bottom corners meet the plane of the deck inputs deck.* (with deck.connected), with Hunt-Crossley normal forces and regularised Coulomb friction acting on the end-effector" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="contact.box.half_x" valueReference="532" description="Half size of the load&apos;s box along C&apos;s x axis. No default: 0 = not given, refused when contact.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.box.half_y" valueReference="533" description="Half size of the load&apos;s box along C&apos;s y axis. No default: 0 = not given, refused when contact.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.box.half_z" valueReference="534" description="Half size of the load&apos;s box along C&apos;s z axis. No default: 0 = not given, refused when contact.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.box.offset_x" valueReference="535" description="The box&apos;s centre from C&apos;s origin, x in C (its bottom, the face that meets the deck, is its +z face: C&apos;s z points down when level)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.box.offset_y" valueReference="536" description="The box&apos;s centre from C&apos;s origin, y in C (its bottom, the face that meets the deck, is its +z face: C&apos;s z points down when level)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.box.offset_z" valueReference="537" description="The box&apos;s centre from C&apos;s origin, z in C (its bottom, the face that meets the deck, is its +z face: C&apos;s z points down when level)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.stiffness" valueReference="538" description="Stiffness k of the normal force per corner, F_n = k d^e (1 + c d&apos;) at the depth d below the deck and its rate d&apos; (Hunt-Crossley), in N/m^e (N/m for e = 1; no unit declared, since it depends on e). No default: 0 = not given, refused when contact.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.exponent" valueReference="539" description="Exponent e of the depth in the normal force (1 linear, 1.5 Hertz; 1 to 3). No default: 0 = not given, refused when contact.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.damping" valueReference="540" description="Damping c of the normal force, F_n = k d^e (1 + c d&apos;): the coefficient of restitution at a low impact speed v is about 1 - (2/3) c v. No default: 0 = not given, refused when contact.model = 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="s/m" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.friction" valueReference="541" description="Coulomb friction coefficient mu between the box&apos;s corners and the deck (0 = frictionless, the default; steel on dry wood is commonly given as 0.2 to 0.6)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.stick_speed" valueReference="542" description="Regularisation speed v_s of a corner&apos;s friction in its first step on the deck, before it has a stick point (F_t = -mu F_n v_t / max(|v_t|, v_s)), and the slip speed below which a test counts a corner as sticking; after that step the corner is tied to its stick point (docs/model.md, &quot;Contact with the deck&quot;; default 0.01 m/s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.01" unit="m/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="cable.breaking_force" valueReference="543" description="Minimum breaking force of the wire, against which the snatch after a slack episode is judged. No default: 0 = not given" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="N" min="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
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
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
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
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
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
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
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
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="489"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
