<?xml version="1.0" encoding="utf-8"?>
<!-- Ship to ship in libcosim (Open Simulation Platform): the task of fixtures/ship-to-ship.toml
     (docs/control.md, "Ship to ship"). ShipMotion carries the rotator at a crane top 25 m up and
     22 m to starboard and, with receiver.enabled, gives the set point on the deck of a second
     ship 30 m abeam in the same sea: the load held 2 m above the landing point for 60 s, then
     lowered onto it over 20 s, the box under the end-effector (contact.*) then set down on the
     deck. Its rotator.*, target.* and deck.* outputs (the receiving deck
     in A) connect name to same name to the robot's inputs, and the robot's deck.connected is
     true. The robot is the crane-top configuration (spreader 300 kg, its anchors spread 1.5
     times) and starts on the first set point (initial.*, ShipMotion's target.* at t = 0),
     moving with it when the host passes target.*.v_* in initialization. Sea state 3: JONSWAP Hs 1.0 m, Tp 7.5 s, 30 deg off the bows, seed 4.
     Run:   cosim run OspSystemStructure.xml -d 120   (build the FMUs first with `make fmu`),
     or in Python (libcosimpy): CosimExecution.from_osp_config_file("OspSystemStructure.xml"). -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.01</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="ship" source="../../../target/fmu/ShipMotion.fmu" stepSize="0.01">
            <InitialValues>
                <InitialValue variable="sea.hs">
                    <Real value="1.0"/>
                </InitialValue>
                <InitialValue variable="sea.tp">
                    <Real value="7.5"/>
                </InitialValue>
                <InitialValue variable="sea.heading">
                    <Real value="0.5235987755982988"/>
                </InitialValue>
                <InitialValue variable="sea.seed">
                    <Integer value="4"/>
                </InitialValue>
                <InitialValue variable="ship.point.x">
                    <Real value="0.0"/>
                </InitialValue>
                <InitialValue variable="ship.point.y">
                    <Real value="22.0"/>
                </InitialValue>
                <InitialValue variable="ship.point.z">
                    <Real value="-25.0"/>
                </InitialValue>
                <InitialValue variable="receiver.enabled">
                    <Boolean value="true"/>
                </InitialValue>
                <InitialValue variable="receiver.north">
                    <Real value="0.0"/>
                </InitialValue>
                <InitialValue variable="receiver.east">
                    <Real value="30.0"/>
                </InitialValue>
                <InitialValue variable="receiver.heading">
                    <Real value="0.0"/>
                </InitialValue>
                <InitialValue variable="receiver.deck.x">
                    <Real value="0.0"/>
                </InitialValue>
                <InitialValue variable="receiver.deck.y">
                    <Real value="-8.0"/>
                </InitialValue>
                <InitialValue variable="receiver.deck.z">
                    <Real value="-3.0"/>
                </InitialValue>
                <InitialValue variable="landing.height">
                    <Real value="2.0"/>
                </InitialValue>
                <InitialValue variable="landing.hold">
                    <Real value="60.0"/>
                </InitialValue>
                <InitialValue variable="landing.lowering">
                    <Real value="20.0"/>
                </InitialValue>
                <!-- the load held still in N over the deck, with the robot's governor on -->
                <InitialValue variable="landing.hover">
                    <Integer value="1"/>
                </InitialValue>
            </InitialValues>
        </Simulator>
        <Simulator name="robot" source="../../../target/fmu/TwoStageCableRobot.fmu" stepSize="0.01">
            <InitialValues>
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
                <InitialValue variable="spreader.mass">
                    <Real value="300.0"/>
                </InitialValue>
                <InitialValue variable="log.enabled">
                    <Boolean value="false"/>
                </InitialValue>
                <InitialValue variable="control.governor">
                    <Integer value="1"/>
                </InitialValue>
                <!-- the receiving deck is connected: ShipMotion's deck.* -->
                <InitialValue variable="deck.connected">
                    <Boolean value="true"/>
                </InitialValue>
                <!-- contact with the receiving deck: the box that fits the end-effector's pulleys, its
                     bottom 1 m below C, set down on the deck; the contact's figures are
                     assumptions (fixtures/ship-to-ship.toml) -->
                <InitialValue variable="contact.model">
                    <Integer value="1"/>
                </InitialValue>
                <InitialValue variable="contact.box.half_x">
                    <Real value="1.03"/>
                </InitialValue>
                <InitialValue variable="contact.box.half_y">
                    <Real value="2.025"/>
                </InitialValue>
                <InitialValue variable="contact.box.half_z">
                    <Real value="0.5"/>
                </InitialValue>
                <InitialValue variable="contact.box.offset_y">
                    <Real value="1.015"/>
                </InitialValue>
                <InitialValue variable="contact.box.offset_z">
                    <Real value="0.5"/>
                </InitialValue>
                <InitialValue variable="contact.stiffness">
                    <Real value="3e6"/>
                </InitialValue>
                <InitialValue variable="contact.exponent">
                    <Real value="1.5"/>
                </InitialValue>
                <InitialValue variable="contact.damping">
                    <Real value="0.5"/>
                </InitialValue>
                <InitialValue variable="contact.friction">
                    <Real value="0.4"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[1].x">
                    <Real value="1.5"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[1].y">
                    <Real value="3.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[2].x">
                    <Real value="-1.5"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[2].y">
                    <Real value="3.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[3].x">
                    <Real value="-1.5"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[3].y">
                    <Real value="3.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[4].x">
                    <Real value="0.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[4].y">
                    <Real value="-3.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[5].x">
                    <Real value="0.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[5].y">
                    <Real value="-3.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[6].x">
                    <Real value="1.5"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[6].y">
                    <Real value="3.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[7].x">
                    <Real value="-1.5"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[7].y">
                    <Real value="3.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[8].x">
                    <Real value="1.5"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[8].y">
                    <Real value="3.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[9].x">
                    <Real value="-1.5"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[9].y">
                    <Real value="3.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[10].x">
                    <Real value="1.5"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[10].y">
                    <Real value="-3.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[11].x">
                    <Real value="1.5"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[11].y">
                    <Real value="3.0"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[12].x">
                    <Real value="-1.5"/>
                </InitialValue>
                <InitialValue variable="anchor.spreader[12].y">
                    <Real value="-3.0"/>
                </InitialValue>
                <!-- the first set point: ShipMotion's target.* at t = 0 -->
                <InitialValue variable="initial.spreader.x">
                    <Real value="-0.02784385161522454"/>
                </InitialValue>
                <InitialValue variable="initial.spreader.y">
                    <Real value="0.03463718524826365"/>
                </InitialValue>
                <InitialValue variable="initial.spreader.z">
                    <Real value="16.476337063255734"/>
                </InitialValue>
                <InitialValue variable="initial.spreader.roll">
                    <Real value="0.0"/>
                </InitialValue>
                <InitialValue variable="initial.spreader.pitch">
                    <Real value="0.0"/>
                </InitialValue>
                <InitialValue variable="initial.spreader.yaw">
                    <Real value="4.4647785743324885e-05"/>
                </InitialValue>
                <InitialValue variable="initial.effector.x">
                    <Real value="-0.02784385161522454"/>
                </InitialValue>
                <InitialValue variable="initial.effector.y">
                    <Real value="0.03463718524826365"/>
                </InitialValue>
                <InitialValue variable="initial.effector.z">
                    <Real value="20.476337063255734"/>
                </InitialValue>
                <InitialValue variable="initial.effector.roll">
                    <Real value="0.007519392502777409"/>
                </InitialValue>
                <InitialValue variable="initial.effector.pitch">
                    <Real value="0.005937608206127397"/>
                </InitialValue>
                <InitialValue variable="initial.effector.yaw">
                    <Real value="4.4647785743324885e-05"/>
                </InitialValue>
            </InitialValues>
        </Simulator>
    </Simulators>
    <Connections>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.north"/>
            <Variable simulator="robot" name="rotator.north"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.east"/>
            <Variable simulator="robot" name="rotator.east"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.down"/>
            <Variable simulator="robot" name="rotator.down"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.roll"/>
            <Variable simulator="robot" name="rotator.roll"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.pitch"/>
            <Variable simulator="robot" name="rotator.pitch"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.yaw"/>
            <Variable simulator="robot" name="rotator.yaw"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.v_north"/>
            <Variable simulator="robot" name="rotator.v_north"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.v_east"/>
            <Variable simulator="robot" name="rotator.v_east"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.v_down"/>
            <Variable simulator="robot" name="rotator.v_down"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.roll_rate"/>
            <Variable simulator="robot" name="rotator.roll_rate"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.pitch_rate"/>
            <Variable simulator="robot" name="rotator.pitch_rate"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.yaw_rate"/>
            <Variable simulator="robot" name="rotator.yaw_rate"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.a_north"/>
            <Variable simulator="robot" name="rotator.a_north"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.a_east"/>
            <Variable simulator="robot" name="rotator.a_east"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.a_down"/>
            <Variable simulator="robot" name="rotator.a_down"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.roll_acc"/>
            <Variable simulator="robot" name="rotator.roll_acc"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.pitch_acc"/>
            <Variable simulator="robot" name="rotator.pitch_acc"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="rotator.yaw_acc"/>
            <Variable simulator="robot" name="rotator.yaw_acc"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.x"/>
            <Variable simulator="robot" name="target.spreader.x"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.y"/>
            <Variable simulator="robot" name="target.spreader.y"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.z"/>
            <Variable simulator="robot" name="target.spreader.z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.roll"/>
            <Variable simulator="robot" name="target.spreader.roll"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.pitch"/>
            <Variable simulator="robot" name="target.spreader.pitch"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.yaw"/>
            <Variable simulator="robot" name="target.spreader.yaw"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.x"/>
            <Variable simulator="robot" name="target.effector.x"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.y"/>
            <Variable simulator="robot" name="target.effector.y"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.z"/>
            <Variable simulator="robot" name="target.effector.z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.roll"/>
            <Variable simulator="robot" name="target.effector.roll"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.pitch"/>
            <Variable simulator="robot" name="target.effector.pitch"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.yaw"/>
            <Variable simulator="robot" name="target.effector.yaw"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.v_x"/>
            <Variable simulator="robot" name="target.spreader.v_x"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.v_y"/>
            <Variable simulator="robot" name="target.spreader.v_y"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.v_z"/>
            <Variable simulator="robot" name="target.spreader.v_z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.roll_rate"/>
            <Variable simulator="robot" name="target.spreader.roll_rate"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.pitch_rate"/>
            <Variable simulator="robot" name="target.spreader.pitch_rate"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.yaw_rate"/>
            <Variable simulator="robot" name="target.spreader.yaw_rate"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.v_x"/>
            <Variable simulator="robot" name="target.effector.v_x"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.v_y"/>
            <Variable simulator="robot" name="target.effector.v_y"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.v_z"/>
            <Variable simulator="robot" name="target.effector.v_z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.roll_rate"/>
            <Variable simulator="robot" name="target.effector.roll_rate"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.pitch_rate"/>
            <Variable simulator="robot" name="target.effector.pitch_rate"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.yaw_rate"/>
            <Variable simulator="robot" name="target.effector.yaw_rate"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.a_x"/>
            <Variable simulator="robot" name="target.spreader.a_x"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.a_y"/>
            <Variable simulator="robot" name="target.spreader.a_y"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.a_z"/>
            <Variable simulator="robot" name="target.spreader.a_z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.roll_acc"/>
            <Variable simulator="robot" name="target.spreader.roll_acc"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.pitch_acc"/>
            <Variable simulator="robot" name="target.spreader.pitch_acc"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.spreader.yaw_acc"/>
            <Variable simulator="robot" name="target.spreader.yaw_acc"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.a_x"/>
            <Variable simulator="robot" name="target.effector.a_x"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.a_y"/>
            <Variable simulator="robot" name="target.effector.a_y"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.a_z"/>
            <Variable simulator="robot" name="target.effector.a_z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.roll_acc"/>
            <Variable simulator="robot" name="target.effector.roll_acc"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.pitch_acc"/>
            <Variable simulator="robot" name="target.effector.pitch_acc"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="target.effector.yaw_acc"/>
            <Variable simulator="robot" name="target.effector.yaw_acc"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.x"/>
            <Variable simulator="robot" name="deck.x"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.y"/>
            <Variable simulator="robot" name="deck.y"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.z"/>
            <Variable simulator="robot" name="deck.z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.roll"/>
            <Variable simulator="robot" name="deck.roll"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.pitch"/>
            <Variable simulator="robot" name="deck.pitch"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.yaw"/>
            <Variable simulator="robot" name="deck.yaw"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.v_x"/>
            <Variable simulator="robot" name="deck.v_x"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.v_y"/>
            <Variable simulator="robot" name="deck.v_y"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.v_z"/>
            <Variable simulator="robot" name="deck.v_z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.roll_rate"/>
            <Variable simulator="robot" name="deck.roll_rate"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.pitch_rate"/>
            <Variable simulator="robot" name="deck.pitch_rate"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.yaw_rate"/>
            <Variable simulator="robot" name="deck.yaw_rate"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.a_x"/>
            <Variable simulator="robot" name="deck.a_x"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.a_y"/>
            <Variable simulator="robot" name="deck.a_y"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.a_z"/>
            <Variable simulator="robot" name="deck.a_z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.roll_acc"/>
            <Variable simulator="robot" name="deck.roll_acc"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.pitch_acc"/>
            <Variable simulator="robot" name="deck.pitch_acc"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ship" name="deck.yaw_acc"/>
            <Variable simulator="robot" name="deck.yaw_acc"/>
        </VariableConnection>
    </Connections>
</OspSystemStructure>
