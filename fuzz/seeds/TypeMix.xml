<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="TypeMix"
  guid="{5a1f3c2e-0d4b-4e8a-9c61-d2a7b3e40003}"
  description="One parameter of every FMI 2.0 type; outputs of three types, declared out of type order"
  generationTool="railbridge tests/fmus"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="TypeMix"
    canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="true"/>
  <TypeDefinitions>
    <SimpleType name="Shape" description="the signal s(t)">
      <Enumeration>
        <Item name="constant" value="1" description="s = 1"/>
        <Item name="ramp" value="2" description="s = t"/>
        <Item name="parabola" value="3" description="s = t^2"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="active" valueReference="1" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="count" valueReference="2" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="label_length" valueReference="3" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="gain" valueReference="0" causality="parameter" variability="fixed" initial="exact">
      <Real start="2"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="offset" valueReference="0" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="enabled" valueReference="0" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="label" valueReference="0" causality="parameter" variability="fixed" initial="exact">
      <String start="abc"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="shape" valueReference="1" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Shape" start="2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
