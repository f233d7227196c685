<?xml version="1.0" encoding="utf-8"?>
<!-- Two-way coupling: the Vessel FMU (a supply vessel in sea state 4 that feels the load, from
     the same library) moves the robot's rotator, and the robot's load on the crane point,
     rotator.force.north|east|down (N) and rotator.moment.north|east|down (N m, about the
     rotator origin), both in the inertial NED frame, goes back to the vessel.
     The cables' load reaches the vessel one communication step late (co-simulation): keep the
     step small against the vessel's natural periods (10 ms here; docs/coupling.md gives the
     limits). With your own vessel FMU, replace source="...Vessel.fmu" and name its motion
     outputs and load inputs in <modelName>_OspModelDescription.xml with the groups of
     Vessel_OspModelDescription.xml. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.01</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="vessel" source="../../../target/fmu/Vessel.fmu" stepSize="0.01"/>
        <Simulator name="robot" source="../../../target/fmu/TwoStageCableRobot.fmu" stepSize="0.01"/>
    </Simulators>
    <Connections>
        <VariableGroupConnection>
            <VariableGroup simulator="vessel" name="linear displacement"/>
            <VariableGroup simulator="robot" name="rotator linear displacement"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="vessel" name="angular displacement"/>
            <VariableGroup simulator="robot" name="rotator angular displacement"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="vessel" name="linear velocity"/>
            <VariableGroup simulator="robot" name="rotator linear velocity"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="vessel" name="angular velocity"/>
            <VariableGroup simulator="robot" name="rotator angular velocity"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="vessel" name="linear acceleration"/>
            <VariableGroup simulator="robot" name="rotator linear acceleration"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="vessel" name="angular acceleration"/>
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
