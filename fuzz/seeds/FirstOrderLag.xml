<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FirstOrderLag" guid="0a09c486-f77f-11f1-8395-02fc00000001" generationTool="PythonFMU 0.7.0" generationDateAndTime="2026-12-14T05:27:22+00:00" variableNamingConvention="structured" description="tau dy/dt = gain u - y, explicit Euler per communication step" author="railbridge tests">
	<CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="false" canSerializeFMUstate="false" modelIdentifier="FirstOrderLag" canNotUseMemoryManagementFunctions="true"/>
	<LogCategories>
		<Category name="logStatusWarning" description="Log messages with fmi2Warning status."/>
		<Category name="logStatusDiscard" description="Log messages with fmi2Discard status."/>
		<Category name="logStatusError" description="Log messages with fmi2Error status."/>
		<Category name="logStatusFatal" description="Log messages with fmi2Fatal status."/>
		<Category name="logAll" description="Log all messages."/>
	</LogCategories>
	<ModelVariables>
		<ScalarVariable name="tau" valueReference="0" causality="parameter" variability="fixed">
			<Real start="0.5"/>
		</ScalarVariable>
		<ScalarVariable name="gain" valueReference="1" causality="parameter" variability="fixed">
			<Real start="2"/>
		</ScalarVariable>
		<ScalarVariable name="y0" valueReference="2" causality="parameter" variability="fixed">
			<Real start="0.25"/>
		</ScalarVariable>
		<ScalarVariable name="u" valueReference="3" causality="input">
			<Real start="0"/>
		</ScalarVariable>
		<ScalarVariable name="y" valueReference="4" causality="output">
			<Real/>
		</ScalarVariable>
		<ScalarVariable name="steps" valueReference="5" causality="output" variability="discrete">
			<Integer/>
		</ScalarVariable>
	</ModelVariables>
	<ModelStructure>
		<Outputs>
			<Unknown index="5"/>
			<Unknown index="6"/>
		</Outputs>
	</ModelStructure>
</fmiModelDescription>
