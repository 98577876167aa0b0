<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TbccEngine" guid="{e9e496fa-8b72-4fcc-cda6-7ba83757e86a}" description="Turbine-based combined-cycle engine (parallel turbofan and ramjet sharing a mixed-compression inlet and a nozzle): installed performance for vehicle trajectory simulation" version="0.1.0" generationTool="tbcc FMI export layer 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TbccEngine" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="flight.Mach" valueReference="0" description="Flight Mach number" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="flight.altitude" valueReference="1" description="Geometric flight altitude above sea level" causality="input" variability="continuous">
      <Real unit="m" displayUnit="ft" min="0.0" max="30000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="flight.deltaISA" valueReference="2" description="Ambient temperature offset from the standard day (the range keeps the coldest stratosphere above the gas model's 180 K)" causality="input" variability="continuous">
      <Real unit="K" min="-35.0" max="35.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ambient.T" valueReference="3" description="Ambient static temperature (station 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="ambient.p" valueReference="4" description="Ambient static pressure (station 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <ScalarVariable name="ambient.rho" valueReference="5" description="Ambient density (station 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="ambient.a" valueReference="6" description="Ambient speed of sound (station 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="freestream.V" valueReference="7" description="Flight speed (station 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="freestream.Tt" valueReference="8" description="Free-stream total temperature, thermally perfect air (station 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="freestream.Pt" valueReference="9" description="Free-stream total pressure, thermally perfect air (station 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <ScalarVariable name="control.throttle" valueReference="10" description="Power demand, in the meaning of control.throttleMeaning; with its default 0: turbofan idle (0) to maximum dry (1); ramjet lean to rich limit in ramjet mode; through a transition the installed thrust at its start is held instead (the turbofan throttled below this setting while the ramjet is at its lean limit)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="control.afterburner" valueReference="11" description="Afterburner demand: off (0), lowest (just above 0) to highest reheat temperature (1)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="control.mode" valueReference="12" description="Mode command: 0 automatic (transition at transition.Mach), 1 turbofan only, 2 ramjet only" causality="input" variability="discrete">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="transition.Mach" valueReference="13" description="Flight Mach number at which the automatic turbofan-to-ramjet transition starts (Wang et al. 2011: 2.0 to 3.5); where the ramjet cannot yet carry the installed thrust the air valve waits, both engines running, until it can or Tt2 reaches limits.Tt2Max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="2.0" max="3.5" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="transition.hysteresis" valueReference="14" description="The reverse transition starts this far below transition.Mach" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.5" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="transition.valveRate" valueReference="15" description="Air-valve rate limit, full strokes per second (the valve may wait for the ramjet: see transition.Mach)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.01" max="10.0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="ramjet.ignitionDelay" valueReference="16" description="Time from the first ramjet fuel to a stable flame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="10.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ramjet.ignitionMach" valueReference="17" description="Lowest flight Mach number at which the ramjet burns" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.2" max="3.0" start="1.8"/>
    </ScalarVariable>
    <ScalarVariable name="limits.Tt2Max" valueReference="18" description="Fan-face total temperature at which the transition starts early, and above which the running turbofan is over temperature" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="300.0" max="1000.0" start="800.0"/>
    </ScalarVariable>
    <ScalarVariable name="inlet.designMach" valueReference="19" description="Design (shock-on-lip) Mach number of the five-shock inlet" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="3.0" max="5.0" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="engine.count" valueReference="20" description="Number of identical engines the outputs are for" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="16" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="engine.scale" valueReference="21" description="Size of one engine relative to the engine definition (airflow and thrust scale with it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="20.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="engine.definition" valueReference="22" description="Turbofan definition file in the FMU's resources/engines/" causality="parameter" variability="fixed" initial="exact">
      <String start="tbcc_turbofan.json"/>
    </ScalarVariable>
    <ScalarVariable name="solver.subStep" valueReference="23" description="Longest internal sub-step of the engine dynamics; a communication step holds at most 1000 of them (fmi2DoStep refuses a longer step with fmi2Error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="0.1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="thrust.installed" valueReference="24" description="Installed thrust: net thrust minus the installation drags (negative when they exceed it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="thrust.net" valueReference="25" description="Net thrust: gross thrust minus the ram drag of the engines' air" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="thrust.gross" valueReference="26" description="Gross thrust of the shared nozzle" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="drag.spillage" valueReference="27" description="Spillage (additive) drag with cowl-lip suction" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="drag.bleed" valueReference="28" description="Boundary-layer bleed drag" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="drag.bypass" valueReference="29" description="Bypass-door drag of the air neither engine takes" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="drag.base" valueReference="30" description="Nozzle base (boattail) drag" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="drag.total" valueReference="31" description="Total installation drag" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="airflow.captured" valueReference="32" description="Air entering the cowl" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="airflow.turbofan" valueReference="33" description="Air through the turbofan" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="airflow.ramjet" valueReference="34" description="Air through the ramjet" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="airflow.spilled" valueReference="35" description="Air spilled ahead of the cowl lip" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="airflow.bleed" valueReference="36" description="Boundary-layer bleed air" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="airflow.bypass" valueReference="37" description="Air the inlet bypasses overboard: through its bypass doors and, while the terminal shock stands inside the cowl near restart, its throat stability bypass" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="fuel.massFlow" valueReference="38" description="Total fuel flow" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="fuel.turbofan" valueReference="39" description="Turbofan fuel flow (main burner and afterburner)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="fuel.ramjet" valueReference="40" description="Ramjet fuel flow" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="performance.sfcInstalled" valueReference="41" description="Installed specific fuel consumption 3600 Wf / F_installed (0 unless the installed thrust is positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/(N.h)"/>
    </ScalarVariable>
    <ScalarVariable name="performance.ispInstalled" valueReference="42" description="Installed specific impulse F_installed / (Wf g0) (0 unless thrust is positive and fuel flows)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="inlet.recovery" valueReference="43" description="Total-pressure recovery Pt2/Pt0: shock system times subsonic diffuser" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="inlet.shockRecovery" valueReference="44" description="Total-pressure recovery of the shock system alone" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="inlet.Tt2" valueReference="45" description="Engine-face total temperature (station 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="inlet.Pt2" valueReference="46" description="Engine-face total pressure (station 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <ScalarVariable name="inlet.massFlowRatio" valueReference="47" description="Captured air over the free-stream flow through the capture area (0 at Mach 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="inlet.unstarted" valueReference="48" description="The mixed-compression inlet is unstarted (the demand cannot be held with a started inlet)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="turbofan.N1" valueReference="49" description="Low-pressure spool speed, percent of design" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="turbofan.N2" valueReference="50" description="High-pressure spool speed, percent of design" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="turbofan.Tt4" valueReference="51" description="Turbofan burner exit total temperature (free-stream total temperature when shut down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="turbofan.surgeMargin" valueReference="52" description="Smallest constant-speed surge margin of fan, LPC and HPC (0 when not running)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ramjet.Tt4" valueReference="53" description="Ramjet combustor exit total temperature (free-stream total temperature when unlit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="ramjet.equivalenceRatio" valueReference="54" description="Ramjet equivalence ratio (0 when unlit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="mode.current" valueReference="55" description="0 turbofan, 1 transition, 2 ramjet, 3 shut down" causality="output" variability="discrete" initial="calculated">
      <Integer min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="transition.fraction" valueReference="56" description="Progress of the transition: air-valve position from the turbofan (0) to the ramjet (1) side" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="limits.overTemperature" valueReference="57" description="The running turbofan's fan-face temperature is above limits.Tt2Max or its Tt4 above the definition's limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="gas.chemistry" valueReference="58" description="Chemistry of the turbofan's burner and afterburner, the ramjet combustor and the nozzles: 0 frozen complete-combustion products (fast), 1 chemical equilibrium (NASA CEA method, tabulated; built on first use, about 1 s): equilibrium burner exits, nozzles expanding with shifting equilibrium (docs/gas.md 9.7)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.throttleMeaning" valueReference="59" description="Meaning of control.throttle: 0 per engine (default): the turbofan's power lever, idle to maximum dry, in turbofan mode and the ramjet's equivalence-ratio schedule, lean to rich limit, in ramjet mode; 1 thrust demand (experimental): F_min + throttle (F_max - F_min) of the installed thrust available at the flight condition in every mode, each engine set feed-forward from its tabulated steady thrust (trimmed on first use, about 0.25 s at a new flight condition); not the default: it steps the installed thrust by up to 1.2 % on part-throttle 0.1 Mach/s climbs, and 3 of the 17 transitions that hold it with the per-engine meaning lose it (after-drops of 11.6 and 12.9 % among them; docs/tbcc.md, Throttle)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="2 3"/>
      <Unknown index="5" dependencies="2 3"/>
      <Unknown index="6" dependencies="2 3"/>
      <Unknown index="7" dependencies="2 3"/>
      <Unknown index="8" dependencies="1 2 3"/>
      <Unknown index="9" dependencies="1 2 3"/>
      <Unknown index="10" dependencies="1 2 3"/>
      <Unknown index="25" dependencies="1 2 3 11 12 13"/>
      <Unknown index="26" dependencies="1 2 3 11 12 13"/>
      <Unknown index="27" dependencies="1 2 3 11 12 13"/>
      <Unknown index="28" dependencies="1 2 3 11 12 13"/>
      <Unknown index="29" dependencies="1 2 3 11 12 13"/>
      <Unknown index="30" dependencies="1 2 3 11 12 13"/>
      <Unknown index="31" dependencies="1 2 3 11 12 13"/>
      <Unknown index="32" dependencies="1 2 3 11 12 13"/>
      <Unknown index="33" dependencies="1 2 3 11 12 13"/>
      <Unknown index="34" dependencies="1 2 3 11 12 13"/>
      <Unknown index="35" dependencies="1 2 3 11 12 13"/>
      <Unknown index="36" dependencies="1 2 3 11 12 13"/>
      <Unknown index="37" dependencies="1 2 3 11 12 13"/>
      <Unknown index="38" dependencies="1 2 3 11 12 13"/>
      <Unknown index="39" dependencies="1 2 3 11 12 13"/>
      <Unknown index="40" dependencies="1 2 3 11 12 13"/>
      <Unknown index="41" dependencies="1 2 3 11 12 13"/>
      <Unknown index="42" dependencies="1 2 3 11 12 13"/>
      <Unknown index="43" dependencies="1 2 3 11 12 13"/>
      <Unknown index="44" dependencies="1 2 3 11 12 13"/>
      <Unknown index="45" dependencies="1 2 3 11 12 13"/>
      <Unknown index="46" dependencies="1 2 3 11 12 13"/>
      <Unknown index="47" dependencies="1 2 3 11 12 13"/>
      <Unknown index="48" dependencies="1 2 3 11 12 13"/>
      <Unknown index="49" dependencies="1 2 3 11 12 13"/>
      <Unknown index="50" dependencies="1 2 3 11 12 13"/>
      <Unknown index="51" dependencies="1 2 3 11 12 13"/>
      <Unknown index="52" dependencies="1 2 3 11 12 13"/>
      <Unknown index="53" dependencies="1 2 3 11 12 13"/>
      <Unknown index="54" dependencies="1 2 3 11 12 13"/>
      <Unknown index="55" dependencies="1 2 3 11 12 13"/>
      <Unknown index="56" dependencies="1 2 3 11 12 13"/>
      <Unknown index="57" dependencies="1 2 3 11 12 13"/>
      <Unknown index="58" dependencies="1 2 3 11 12 13"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="2 3"/>
      <Unknown index="5" dependencies="2 3"/>
      <Unknown index="6" dependencies="2 3"/>
      <Unknown index="7" dependencies="2 3"/>
      <Unknown index="8" dependencies="1 2 3"/>
      <Unknown index="9" dependencies="1 2 3"/>
      <Unknown index="10" dependencies="1 2 3"/>
      <Unknown index="25" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="26" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="27" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="28" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="29" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="30" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="31" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="32" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="33" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="34" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="35" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="36" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="37" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="38" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="39" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="40" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="41" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="42" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="43" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="44" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="45" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="46" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="47" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="48" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="49" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="50" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="51" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="52" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="53" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="54" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="55" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="56" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="57" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
      <Unknown index="58" dependencies="1 2 3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 59 60"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
