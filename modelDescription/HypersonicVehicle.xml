<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HypersonicVehicle" guid="{71d6d2cb-71f9-2fb2-ed9a-8bf332a4a6a9}" description="Point-mass hypersonic vehicle in the vertical plane (NASA winged-cone aerodynamics) with take-off, constant-dynamic-pressure climb and speed-hold guidance, for coupling to the TBCC engine" version="0.1.0" generationTool="tbcc FMI export layer 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HypersonicVehicle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <DisplayUnit name="%" factor="100.0" offset="0.0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="km" factor="0.001" offset="0.0"/>
      <DisplayUnit name="ft" factor="3.280839895013123" offset="0.0"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="ft2" factor="10.763910416709722" offset="0.0"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1.0" offset="-273.15"/>
      <DisplayUnit name="degR" factor="1.8" offset="0.0"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="kPa" factor="0.001" offset="0.0"/>
      <DisplayUnit name="bar" factor="1e-5" offset="0.0"/>
      <DisplayUnit name="psi" factor="0.00014503773773020924" offset="0.0"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6" offset="0.0"/>
      <DisplayUnit name="ft/s" factor="3.280839895013123" offset="0.0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="lbm" factor="2.2046226218487757" offset="0.0"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="lbm/s" factor="2.2046226218487757" offset="0.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001" offset="0.0"/>
      <DisplayUnit name="lbf" factor="0.2248089430997105" offset="0.0"/>
    </Unit>
    <Unit name="kg/(N.h)">
      <BaseUnit m="-1" s="1" factor="0.0002777777777777778"/>
      <DisplayUnit name="lbm/(lbf.h)" factor="9.80665" offset="0.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721" offset="0.0"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001" offset="0.0"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning, with the reason"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard, with the reason"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal, with the reason"/>
    <Category name="logEvents" description="Model events: mode changes, limits reached, solver fallbacks"/>
    <Category name="logAll" description="Every message, including each FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="600.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="engine.thrust" valueReference="0" description="Installed thrust of one engine (negative when installation drag exceeds it)" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-500000.0" max="2000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="engine.fuelFlow" valueReference="1" description="Fuel flow of one engine" causality="input" variability="continuous">
      <Real unit="kg/s" min="0.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="engine.count" valueReference="2" description="Number of engines" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.referenceArea" valueReference="3" description="Aerodynamic reference (wing) area; default: winged-cone, NASA TM-102610" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="ft2" min="1.0" max="2000.0" start="334.73"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.takeoffMass" valueReference="4" description="Take-off mass, fuel included; default: winged-cone, NASA TM-102610" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="lbm" min="1000.0" max="1000000.0" start="136078.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.fuelMass" valueReference="5" description="Fuel mass at take-off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="lbm" min="0.0" max="1000000.0" start="33000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.dragFactor" valueReference="6" description="Factor on the drag of the aerodynamic model" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="3.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="atmosphere.deltaISA" valueReference="7" description="Ambient temperature offset from the standard day" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="runway.altitude" valueReference="8" description="Geometric altitude of the runway (the ground)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="ft" min="0.0" max="5000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.Mach" valueReference="9" description="Mach number at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="6.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="initial.altitude" valueReference="10" description="Geometric altitude at the start; equal to runway.altitude: on the runway" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="ft" min="0.0" max="40000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.flightPathAngle" valueReference="11" description="Flight-path angle at the start (airborne starts only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="guidance.dynamicPressure" valueReference="12" description="Dynamic pressure of the constant-q climb" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" displayUnit="kPa" min="5000.0" max="150000.0" start="50000.0"/>
    </ScalarVariable>
    <ScalarVariable name="guidance.targetMach" valueReference="13" description="Mach number to accelerate to at full throttle and then hold" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.5" max="6.0" start="4.5"/>
    </ScalarVariable>
    <ScalarVariable name="guidance.climbOutHeight" valueReference="14" description="Lowest height above the runway the guidance flies at after lift-off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="ft" min="0.0" max="5000.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="guidance.maxFlightPathAngle" valueReference="15" description="Limit of the commanded flight-path angle (climb and descent)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.017453292519943295" max="1.0471975511965976" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="guidance.alphaMin" valueReference="16" description="Smallest angle of attack the guidance commands" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="0.2617993877991494" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="guidance.alphaMax" valueReference="17" description="Largest angle of attack the guidance commands" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="0.2617993877991494" start="0.20943951023931956"/>
    </ScalarVariable>
    <ScalarVariable name="guidance.alphaRateMax" valueReference="18" description="Largest rate of change of the angle of attack" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0017453292519943296" max="0.3490658503988659" start="0.05235987755982989"/>
    </ScalarVariable>
    <ScalarVariable name="solver.maxStep" valueReference="19" description="Longest Runge-Kutta sub-step inside a communication step; a communication step holds at most 10000 of them (fmi2DoStep refuses a longer step with fmi2Error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="0.1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="flight.Mach" valueReference="20" description="Flight Mach number" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="flight.altitude" valueReference="21" description="Geometric flight altitude above sea level" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="ft" min="0.0" max="86000.0"/>
    </ScalarVariable>
    <ScalarVariable name="flight.deltaISA" valueReference="22" description="Ambient temperature offset from the standard day (the parameter, for the engine)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" min="-50.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="control.throttle" valueReference="23" description="Throttle demand to the engines" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="flight.velocity" valueReference="24" description="Flight speed relative to the air" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="flight.flightPathAngle" valueReference="25" description="Flight-path angle (velocity above the local horizontal)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="flight.angleOfAttack" valueReference="26" description="Angle of attack" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="0.0" max="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="flight.dynamicPressure" valueReference="27" description="Dynamic pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="flight.downrange" valueReference="28" description="Distance flown over the ground (sea-level arc)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="km"/>
    </ScalarVariable>
    <ScalarVariable name="aero.lift" valueReference="29" description="Aerodynamic lift" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="aero.drag" valueReference="30" description="Aerodynamic drag" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.CL" valueReference="31" description="Lift coefficient" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="-0.2" max="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="aero.CD" valueReference="32" description="Drag coefficient (before aero.dragFactor)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion.thrust" valueReference="33" description="Installed thrust of all engines (zero once the fuel is gone)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-4000000.0" max="16000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.mass" valueReference="34" description="Vehicle mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" displayUnit="lbm" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.fuelBurned" valueReference="35" description="Fuel burned since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" displayUnit="lbm" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.fuelRemaining" valueReference="36" description="Fuel left in the tanks" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" displayUnit="lbm" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="guidance.altitudeCommand" valueReference="37" description="Reference altitude of the guidance (constant-q altitude or climb-out floor)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="ft" min="-5000.0" max="86000.0"/>
    </ScalarVariable>
    <ScalarVariable name="guidance.phase" valueReference="38" description="0 take-off roll, 1 climb-out, 2 constant-q climb at full throttle, 3 speed hold, 4 coasting without fuel" causality="output" variability="discrete" initial="calculated">
      <Integer min="0" max="4"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies="1"/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="22" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="23" dependencies="8"/>
      <Unknown index="24" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="25" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="26" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="27" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="28" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="29" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="30" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="31" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="32" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="33" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="34" dependencies="1 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="35" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="36" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="37" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="38" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="39" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
