<?xml version="1.0" encoding="utf-8"?>
<!-- A TEMPLATE for your vessel model: rename the file to <modelName>_OspModelDescription.xml of
     your vessel FMU and replace the refs with the names of its external load inputs (force in N
     and moment in N m, NED order, applied at the crane's rotator point). -->
<OspModelDescription xmlns="http://opensimulationplatform.com/MSMI/OSPModelDescription" version="0.1">
    <UnitDefinitions>
        <Unit name="N">
            <BaseUnit kg="1" m="1" s="-2" rad="0" factor="1.0" offset="0.0"/>
        </Unit>
        <Unit name="N.m">
            <BaseUnit kg="1" m="2" s="-2" rad="0" factor="1.0" offset="0.0"/>
        </Unit>
    </UnitDefinitions>
    <VariableGroups>
        <Force name="external force">
            <Variable ref="external_force.north" unit="N"/>
            <Variable ref="external_force.east" unit="N"/>
            <Variable ref="external_force.down" unit="N"/>
        </Force>
        <Torque name="external moment">
            <Variable ref="external_moment.north" unit="N.m"/>
            <Variable ref="external_moment.east" unit="N.m"/>
            <Variable ref="external_moment.down" unit="N.m"/>
        </Torque>
    </VariableGroups>
</OspModelDescription>
