<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="MassSpringDamper"
  guid="{5a1f3c2e-0d4b-4e8a-9c61-d2a7b3e40002}"
  description="m x'' + c x' + k x = F(t), semi-implicit Euler substeps"
  generationTool="railbridge tests/fmus"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="MassSpringDamper"
    canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.05"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="calculated" description="position">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="v" valueReference="1" causality="output" variability="continuous" initial="calculated" description="velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="F" valueReference="2" causality="input" variability="continuous" description="external force">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="m" valueReference="3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1" min="1e-9"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="c" valueReference="4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0.4" min="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="k" valueReference="5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="4" min="0" nominal="4"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="x0" valueReference="6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="v0" valueReference="7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="n_sub" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="integrator substeps per communication step">
      <Integer start="10" min="1" max="1000"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
      <Unknown index="2"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
