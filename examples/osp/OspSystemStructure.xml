<?xml version="1.0" encoding="utf-8"?>
<!-- ShipMotion drives the cable robot's rotator in libcosim (Open Simulation Platform).
     Run:   cosim run OspSystemStructure.xml -d 60
     or in Python (libcosimpy): CosimExecution.from_osp_config_file("OspSystemStructure.xml").
     The FMU sources are relative to this file: build them first with `make fmu`.
     The ship's six motion groups (pose, Euler rates, accelerations in NED) connect one to one to
     the robot's rotator inputs, so the robot uses the exact rates and accelerations inside its
     steps. The ship FMU's parameters select the sea state; here sea state 4 (Hs 1.9 m, Tp 8.8 s). -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.01</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="ship" source="../../target/fmu/ShipMotion.fmu" stepSize="0.01">
            <InitialValues>
                <!-- sea state 4, as the native runner's fixtures/sea-state-4.toml: JONSWAP,
                     Hs 1.9 m, Tp 8.8 s, waves 40 deg off the starboard bow, seed 4 -->
                <InitialValue variable="ship.mode">
                    <Integer value="0"/>
                </InitialValue>
                <InitialValue variable="sea.hs">
                    <Real value="1.9"/>
                </InitialValue>
                <InitialValue variable="sea.tp">
                    <Real value="8.8"/>
                </InitialValue>
                <InitialValue variable="sea.heading">
                    <Real value="0.6981317007977318"/>
                </InitialValue>
                <InitialValue variable="sea.seed">
                    <Integer value="4"/>
                </InitialValue>
            </InitialValues>
        </Simulator>
        <Simulator name="robot" source="../../target/fmu/TwoStageCableRobot.fmu" stepSize="0.01">
            <InitialValues>
                <!-- the controller's disturbance bound for this sea (as fixtures/sea-state-4.toml) -->
                <InitialValue variable="sea.amplitude.down">
                    <Real value="1.0"/>
                </InitialValue>
                <InitialValue variable="sea.frequency.down">
                    <Real value="0.714"/>
                </InitialValue>
                <InitialValue variable="sea.amplitude.roll">
                    <Real value="0.05"/>
                </InitialValue>
                <InitialValue variable="sea.frequency.roll">
                    <Real value="0.571"/>
                </InitialValue>
                <InitialValue variable="sea.amplitude.pitch">
                    <Real value="0.03"/>
                </InitialValue>
                <InitialValue variable="sea.frequency.pitch">
                    <Real value="0.714"/>
                </InitialValue>
                <InitialValue variable="log.enabled">
                    <Boolean value="false"/>
                </InitialValue>
            </InitialValues>
        </Simulator>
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
    </Connections>
</OspSystemStructure>
