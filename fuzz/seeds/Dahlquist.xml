<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Dahlquist"
  guid="{5a1f3c2e-0d4b-4e8a-9c61-d2a7b3e40001}"
  description="Test equation dx/dt = k x, one explicit Euler step per communication step"
  generationTool="railbridge tests/fmus"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Dahlquist"
    canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="calls that return fmi2Error"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="calculated" description="the state">
      <Real/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="k" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="rate">
      <Real start="-1" unit="1/s"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="x0" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="initial state">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="x_max" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="doStep fails once |x| exceeds this">
      <Real start="1e300"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
