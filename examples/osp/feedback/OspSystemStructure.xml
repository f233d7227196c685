<?xml version="1.0" encoding="utf-8"?>
<!-- Two-way coupling: the robot's load on the ship fed back to a vessel model.
     The robot gets the ship's motion at the crane point (here from ShipMotion, or from your
     vessel model's own motion outputs) and returns rotator.force.north|east|down (N) and
     rotator.moment.north|east|down (N m, about the rotator origin), both in the inertial NED
     frame, as an external load on the vessel.

     "vessel" is YOUR vessel model: replace source="Vessel.fmu" with it and name its external
     load inputs in Vessel_OspModelDescription.xml (a Force group "external force" and a Torque
     group "external moment", three variables each, NED order). If your vessel model also
     outputs the crane point's motion, connect its six motion groups to the robot instead of
     ShipMotion's and drop the "ship" simulator.
     The cables' load is applied one communication step late (co-simulation): keep the step
     small against the vessel's natural periods (10 ms here). -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.01</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="ship" source="../../../target/fmu/ShipMotion.fmu" stepSize="0.01"/>
        <Simulator name="robot" source="../../../target/fmu/TwoStageCableRobot.fmu" stepSize="0.01"/>
        <Simulator name="vessel" source="Vessel.fmu" stepSize="0.01"/>
    </Simulators>
    <Connections>
        <VariableGroupConnection>
            <VariableGroup simulator="ship" name="linear displacement"/>
            <VariableGroup simulator="robot" name="rotator linear displacement"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="ship" name="angular displacement"/>
            <VariableGroup simulator="robot" name="rotator angular displacement"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="ship" name="linear velocity"/>
            <VariableGroup simulator="robot" name="rotator linear velocity"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="ship" name="angular velocity"/>
            <VariableGroup simulator="robot" name="rotator angular velocity"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="ship" name="linear acceleration"/>
            <VariableGroup simulator="robot" name="rotator linear acceleration"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="ship" name="angular acceleration"/>
            <VariableGroup simulator="robot" name="rotator angular acceleration"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="robot" name="rotator force"/>
            <VariableGroup simulator="vessel" name="external force"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="robot" name="rotator moment"/>
            <VariableGroup simulator="vessel" name="external moment"/>
        </VariableGroupConnection>
    </Connections>
</OspSystemStructure>
