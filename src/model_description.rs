//! `modelDescription.xml` of FMI 2.0 read into plain data (FMI 2.0.x standard, chapter 2.2).
//!
//! This module owns the XML and nothing else: it knows no simulation. Every attribute of the
//! standard is kept; elements and attributes the standard does not define (vendor annotations,
//! extensions of newer tools) are skipped with a warning in [`ModelDescription::warnings`].
//! It refuses what no master can run: not XML, an `fmiVersion` other than 2.x, no
//! `<CoSimulation>`. It never panics, whatever the bytes.

use std::collections::HashMap;
use std::fmt;

use quick_xml::events::{BytesStart, Event};
use thiserror::Error;

/// Why a model description was refused. Each message names the element and attribute.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ModelDescriptionError {
    #[error("modelDescription.xml is not valid XML: {0}")]
    NotXml(String),
    #[error("modelDescription.xml: root element is <{0}>, expected <fmiModelDescription>")]
    WrongRoot(String),
    #[error("modelDescription.xml: fmiVersion is {0:?}, this master runs FMI 2.0 only")]
    WrongFmiVersion(String),
    #[error("modelDescription.xml: the FMU has no <CoSimulation> element (Co-Simulation only)")]
    NoCoSimulation,
    #[error("modelDescription.xml: <{element}> lacks the required attribute {attribute}")]
    MissingAttribute {
        element: String,
        attribute: &'static str,
    },
    #[error("modelDescription.xml: <{element}> {attribute}={value:?} is not {expected}")]
    InvalidAttribute {
        element: String,
        attribute: String,
        value: String,
        expected: &'static str,
    },
    #[error("modelDescription.xml: {0}")]
    Invalid(String),
}

type Result<T> = std::result::Result<T, ModelDescriptionError>;

/// The whole of `fmiModelDescription`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: Option<String>,
    pub author: Option<String>,
    pub version: Option<String>,
    pub copyright: Option<String>,
    pub license: Option<String>,
    pub generation_tool: Option<String>,
    pub generation_date_and_time: Option<String>,
    pub variable_naming_convention: VariableNamingConvention,
    pub number_of_event_indicators: Option<u32>,
    pub model_exchange: Option<ModelExchange>,
    pub co_simulation: CoSimulation,
    pub unit_definitions: Vec<Unit>,
    pub type_definitions: Vec<SimpleType>,
    pub log_categories: Vec<LogCategory>,
    pub default_experiment: Option<DefaultExperiment>,
    /// Names of the tools of `<VendorAnnotations>` (their content is theirs, not ours).
    pub vendor_annotations: Vec<String>,
    pub model_variables: Vec<ScalarVariable>,
    pub model_structure: ModelStructure,
    /// What was skipped or looked odd: unknown elements and attributes, duplicate names.
    pub warnings: Vec<String>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum VariableNamingConvention {
    #[default]
    Flat,
    Structured,
}

/// `<CoSimulation>` capability flags (FMI 2.0 §4.3.1).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    /// Spelled `canRunAsynchronuously` in the standard.
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
    pub source_files: Vec<String>,
}

/// `<ModelExchange>` capability flags (FMI 2.0 §3.3.1); parsed, though this master only co-simulates.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelExchange {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub completed_integrator_step_not_needed: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
    pub source_files: Vec<String>,
}

/// `<Unit>` with its SI base-unit exponents and display units.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Unit {
    pub name: String,
    pub base_unit: Option<BaseUnit>,
    pub display_units: Vec<DisplayUnit>,
}

/// value_in_SI = factor · value_in_unit + offset, with the unit's base-unit exponents.
#[derive(Debug, Clone, PartialEq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

/// value_in_display_unit = factor · value_in_unit + offset.
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayUnit {
    pub name: String,
    pub factor: f64,
    pub offset: f64,
}

/// `<SimpleType>` of `<TypeDefinitions>`.
#[derive(Debug, Clone, PartialEq)]
pub struct SimpleType {
    pub name: String,
    pub description: Option<String>,
    pub kind: SimpleTypeKind,
}

#[derive(Debug, Clone, PartialEq)]
pub enum SimpleTypeKind {
    Real(RealAttributes),
    Integer(IntegerAttributes),
    Boolean,
    String,
    Enumeration {
        quantity: Option<String>,
        items: Vec<EnumerationItem>,
    },
}

/// The attributes a Real shares between `<SimpleType>` and `<ScalarVariable>`. On a variable
/// an attribute that is `None` falls back to its declared type.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RealAttributes {
    pub quantity: Option<String>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub relative_quantity: Option<bool>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    pub unbounded: Option<bool>,
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct IntegerAttributes {
    pub quantity: Option<String>,
    pub min: Option<i32>,
    pub max: Option<i32>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct EnumerationItem {
    pub name: String,
    pub value: i32,
    pub description: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct LogCategory {
    pub name: String,
    pub description: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The five FMI 2.0 base types of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ValueType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// `<ScalarVariable>`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: Variability,
    /// As written, or else the default of the standard's table for causality × variability
    /// (FMI 2.0 §2.2.7); `None` where the standard defines none (e.g. `independent`).
    pub initial: Option<Initial>,
    /// Whether `initial` was written in the file (rather than defaulted).
    pub initial_given: bool,
    pub can_handle_multiple_set_per_time_instant: Option<bool>,
    pub kind: VariableKind,
}

/// The type element of a variable with its type-specific attributes.
#[derive(Debug, Clone, PartialEq)]
pub enum VariableKind {
    Real {
        declared_type: Option<String>,
        attributes: RealAttributes,
        start: Option<f64>,
        /// 1-based index of the variable this one is the derivative of.
        derivative: Option<u32>,
        reinit: bool,
    },
    Integer {
        declared_type: Option<String>,
        attributes: IntegerAttributes,
        start: Option<i32>,
    },
    Boolean {
        declared_type: Option<String>,
        start: Option<bool>,
    },
    String {
        declared_type: Option<String>,
        start: Option<String>,
    },
    Enumeration {
        declared_type: String,
        quantity: Option<String>,
        min: Option<i32>,
        max: Option<i32>,
        start: Option<i32>,
    },
}

/// `<ModelStructure>`; indices are 1-based into `model_variables`, as in the file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelStructure {
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Unknown {
    pub index: u32,
    /// `None`: dependencies not given (depends on all knowns); `Some([])`: on none.
    pub dependencies: Option<Vec<u32>>,
    pub dependencies_kind: Option<Vec<DependencyKind>>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DependencyKind {
    Dependent,
    Constant,
    Fixed,
    Tunable,
    Discrete,
}

impl fmt::Display for Causality {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        })
    }
}

impl fmt::Display for Variability {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        })
    }
}

impl fmt::Display for Initial {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        })
    }
}

impl fmt::Display for ValueType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{self:?}")
    }
}

impl ScalarVariable {
    pub fn value_type(&self) -> ValueType {
        match self.kind {
            VariableKind::Real { .. } => ValueType::Real,
            VariableKind::Integer { .. } => ValueType::Integer,
            VariableKind::Boolean { .. } => ValueType::Boolean,
            VariableKind::String { .. } => ValueType::String,
            VariableKind::Enumeration { .. } => ValueType::Enumeration,
        }
    }

    pub fn declared_type(&self) -> Option<&str> {
        match &self.kind {
            VariableKind::Real { declared_type, .. }
            | VariableKind::Integer { declared_type, .. }
            | VariableKind::Boolean { declared_type, .. }
            | VariableKind::String { declared_type, .. } => declared_type.as_deref(),
            VariableKind::Enumeration { declared_type, .. } => Some(declared_type),
        }
    }

    /// The start value as the file writes it, for display.
    pub fn start_text(&self) -> Option<String> {
        match &self.kind {
            VariableKind::Real { start, .. } => start.map(|v| v.to_string()),
            VariableKind::Integer { start, .. } | VariableKind::Enumeration { start, .. } => {
                start.map(|v| v.to_string())
            }
            VariableKind::Boolean { start, .. } => start.map(|v| v.to_string()),
            VariableKind::String { start, .. } => start.clone(),
        }
    }
}

impl ModelDescription {
    /// Parses the bytes of a `modelDescription.xml`.
    pub fn parse(bytes: &[u8]) -> Result<Self> {
        parse(bytes)
    }

    /// The variable called `name`, if any.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.iter().find(|v| v.name == name)
    }

    pub fn simple_type(&self, name: &str) -> Option<&SimpleType> {
        self.type_definitions.iter().find(|t| t.name == name)
    }

    pub fn unit(&self, name: &str) -> Option<&Unit> {
        self.unit_definitions.iter().find(|u| u.name == name)
    }

    /// The variables of causality `output`, in the file's order.
    pub fn outputs(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.model_variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
    }

    /// The unit of a Real variable: its own, else its declared type's.
    pub fn unit_of<'a>(&'a self, variable: &'a ScalarVariable) -> Option<&'a str> {
        let VariableKind::Real {
            declared_type,
            attributes,
            ..
        } = &variable.kind
        else {
            return None;
        };
        attributes.unit.as_deref().or_else(|| {
            declared_type
                .as_deref()
                .and_then(|t| self.simple_type(t))
                .and_then(|t| match &t.kind {
                    SimpleTypeKind::Real(a) => a.unit.as_deref(),
                    _ => None,
                })
        })
    }

    /// The items of an Enumeration variable's declared type.
    pub fn enumeration_items<'a>(
        &'a self,
        variable: &'a ScalarVariable,
    ) -> Option<&'a [EnumerationItem]> {
        let VariableKind::Enumeration { declared_type, .. } = &variable.kind else {
            return None;
        };
        match &self.simple_type(declared_type)?.kind {
            SimpleTypeKind::Enumeration { items, .. } => Some(items),
            _ => None,
        }
    }
}

/// Parses the bytes of a `modelDescription.xml` (the fuzz target's entry point).
pub fn parse(bytes: &[u8]) -> Result<ModelDescription> {
    let root = read_tree(bytes)?;
    let mut warnings = Vec::new();
    let description = read_model_description(&root, &mut warnings)?;
    Ok(ModelDescription {
        warnings,
        ..description
    })
}

// ---------------------------------------------------------------------------------------------
// A small element tree built from quick-xml's events. Text content is not needed: FMI 2.0
// puts everything in attributes.

#[derive(Debug, Default)]
struct Element {
    name: String,
    attributes: Vec<(String, String)>,
    children: Vec<Element>,
}

/// Deeper elements are not FMI's (its deepest is 5 levels); their content is not kept, which
/// also bounds the recursion when the tree is dropped.
const MAX_DEPTH: usize = 32;

fn read_tree(bytes: &[u8]) -> Result<Element> {
    let not_xml = |e: &dyn std::fmt::Display| ModelDescriptionError::NotXml(e.to_string());
    let mut reader = quick_xml::Reader::from_reader(bytes);
    reader.config_mut().check_end_names = true;
    let mut buf = Vec::new();
    // The open elements; index 0 is a virtual document node.
    let mut stack: Vec<Element> = vec![Element::default()];
    let mut skipped_depth = 0usize;
    loop {
        let event = reader
            .read_event_into(&mut buf)
            .map_err(|e| not_xml(&format!("{e} (at byte {})", reader.error_position())))?;
        match event {
            Event::Start(start) => {
                if skipped_depth > 0 || stack.len() > MAX_DEPTH {
                    skipped_depth += 1;
                } else {
                    stack.push(element_of(&start)?);
                }
            }
            Event::Empty(start) if skipped_depth == 0 && stack.len() <= MAX_DEPTH => {
                let element = element_of(&start)?;
                attach(&mut stack, element)?;
            }
            Event::End(_) => {
                if skipped_depth > 0 {
                    skipped_depth -= 1;
                } else {
                    let element = stack
                        .pop()
                        .filter(|_| !stack.is_empty())
                        .ok_or_else(|| not_xml(&"unbalanced end tag"))?;
                    attach(&mut stack, element)?;
                }
            }
            Event::Text(text) if stack.len() == 1 && !text.iter().all(u8::is_ascii_whitespace) => {
                return Err(not_xml(&"text outside the root element"));
            }
            Event::Eof => break,
            _ => {}
        }
        buf.clear();
    }
    if stack.len() != 1 || skipped_depth != 0 {
        let open = stack.last().map(|e| e.name.clone()).unwrap_or_default();
        return Err(not_xml(&format!("unexpected end of file inside <{open}>")));
    }
    let mut document = stack.pop().unwrap_or_default();
    if document.children.len() != 1 {
        return Err(not_xml(&"expected exactly one root element"));
    }
    Ok(document.children.remove(0))
}

fn attach(stack: &mut [Element], element: Element) -> Result<()> {
    if stack.len() == 1 && !stack[0].children.is_empty() {
        return Err(ModelDescriptionError::NotXml(
            "more than one root element".to_string(),
        ));
    }
    if let Some(parent) = stack.last_mut() {
        parent.children.push(element);
    }
    Ok(())
}

fn element_of(start: &BytesStart) -> Result<Element> {
    let not_xml = |e: &dyn std::fmt::Display| ModelDescriptionError::NotXml(e.to_string());
    let name = std::str::from_utf8(start.name().as_ref())
        .map_err(|e| not_xml(&e))?
        .to_string();
    let mut attributes = Vec::new();
    for attribute in start.attributes() {
        let attribute = attribute.map_err(|e| not_xml(&format!("in <{name}>: {e}")))?;
        let key = std::str::from_utf8(attribute.key.as_ref())
            .map_err(|e| not_xml(&e))?
            .to_string();
        let value = attribute
            .unescape_value()
            .map_err(|e| not_xml(&format!("in <{name}> {key}: {e}")))?
            .into_owned();
        attributes.push((key, value));
    }
    Ok(Element {
        name,
        attributes,
        children: Vec::new(),
    })
}

// ---------------------------------------------------------------------------------------------
// Reading attributes with the element named in every error.

impl Element {
    fn attribute(&self, key: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    fn string(&self, key: &str) -> Option<String> {
        self.attribute(key).map(str::to_string)
    }

    fn required(&self, key: &'static str) -> Result<String> {
        self.string(key)
            .ok_or_else(|| ModelDescriptionError::MissingAttribute {
                element: self.label(),
                attribute: key,
            })
    }

    /// `<ScalarVariable name="x">` reads better in an error than `<ScalarVariable>`.
    fn label(&self) -> String {
        match self.attribute("name") {
            Some(name) => format!("{} name=\"{name}\"", self.name),
            None => self.name.clone(),
        }
    }

    fn parsed<T: std::str::FromStr>(&self, key: &str, expected: &'static str) -> Result<Option<T>> {
        match self.attribute(key) {
            None => Ok(None),
            Some(text) => text.trim().parse::<T>().map(Some).map_err(|_| {
                ModelDescriptionError::InvalidAttribute {
                    element: self.label(),
                    attribute: key.to_string(),
                    value: text.to_string(),
                    expected,
                }
            }),
        }
    }

    fn real(&self, key: &str) -> Result<Option<f64>> {
        self.parsed(key, "a real number")
    }

    fn integer(&self, key: &str) -> Result<Option<i32>> {
        self.parsed(key, "an integer")
    }

    fn unsigned(&self, key: &str) -> Result<Option<u32>> {
        self.parsed(key, "an unsigned integer")
    }

    fn boolean(&self, key: &str) -> Result<Option<bool>> {
        match self.attribute(key) {
            None => Ok(None),
            Some(text) => parse_xml_boolean(text).map(Some).ok_or_else(|| {
                ModelDescriptionError::InvalidAttribute {
                    element: self.label(),
                    attribute: key.to_string(),
                    value: text.to_string(),
                    expected: "a boolean (true, false, 1, 0)",
                }
            }),
        }
    }

    fn flag(&self, key: &str) -> Result<bool> {
        Ok(self.boolean(key)?.unwrap_or(false))
    }

    fn choice<T: Copy>(
        &self,
        key: &str,
        choices: &[(&str, T)],
        expected: &'static str,
    ) -> Result<Option<T>> {
        match self.attribute(key) {
            None => Ok(None),
            Some(text) => choices
                .iter()
                .find(|(name, _)| *name == text.trim())
                .map(|(_, value)| Some(*value))
                .ok_or_else(|| ModelDescriptionError::InvalidAttribute {
                    element: self.label(),
                    attribute: key.to_string(),
                    value: text.to_string(),
                    expected,
                }),
        }
    }

    /// A whitespace-separated list of unsigned integers (ModelStructure dependencies).
    fn index_list(&self, key: &str) -> Result<Option<Vec<u32>>> {
        let Some(text) = self.attribute(key) else {
            return Ok(None);
        };
        text.split_whitespace()
            .map(|item| {
                item.parse::<u32>()
                    .map_err(|_| ModelDescriptionError::InvalidAttribute {
                        element: self.label(),
                        attribute: key.to_string(),
                        value: text.to_string(),
                        expected: "a list of unsigned integers",
                    })
            })
            .collect::<Result<Vec<_>>>()
            .map(Some)
    }

    fn warn_unknown_attributes(&self, known: &[&str], warnings: &mut Vec<String>) {
        for (key, _) in &self.attributes {
            // Namespace declarations and xsi:* attributes are XML's, not unknown.
            if !known.contains(&key.as_str())
                && !key.starts_with("xmlns")
                && !key.starts_with("xsi:")
            {
                warnings.push(format!(
                    "ignored unknown attribute {key} of <{}>",
                    self.label()
                ));
            }
        }
    }
}

/// xs:boolean: `true`, `false`, `1`, `0` (surrounding whitespace allowed).
pub fn parse_xml_boolean(text: &str) -> Option<bool> {
    match text.trim() {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}

fn warn_unknown_element(parent: &Element, child: &Element, warnings: &mut Vec<String>) {
    warnings.push(format!(
        "ignored unknown element <{}> in <{}>",
        child.name, parent.name
    ));
}

// ---------------------------------------------------------------------------------------------
// The elements of FMI 2.0, top-down.

fn read_model_description(root: &Element, warnings: &mut Vec<String>) -> Result<ModelDescription> {
    if root.name != "fmiModelDescription" {
        return Err(ModelDescriptionError::WrongRoot(root.name.clone()));
    }
    let fmi_version = root.required("fmiVersion")?;
    if !fmi_version.trim().starts_with("2.") {
        return Err(ModelDescriptionError::WrongFmiVersion(fmi_version));
    }
    root.warn_unknown_attributes(
        &[
            "fmiVersion",
            "modelName",
            "guid",
            "description",
            "author",
            "version",
            "copyright",
            "license",
            "generationTool",
            "generationDateAndTime",
            "variableNamingConvention",
            "numberOfEventIndicators",
        ],
        warnings,
    );
    let mut md = ModelDescription {
        model_name: root.required("modelName")?,
        guid: root.required("guid")?,
        description: root.string("description"),
        author: root.string("author"),
        version: root.string("version"),
        copyright: root.string("copyright"),
        license: root.string("license"),
        generation_tool: root.string("generationTool"),
        generation_date_and_time: root.string("generationDateAndTime"),
        variable_naming_convention: root
            .choice(
                "variableNamingConvention",
                &[
                    ("flat", VariableNamingConvention::Flat),
                    ("structured", VariableNamingConvention::Structured),
                ],
                "flat or structured",
            )?
            .unwrap_or_default(),
        number_of_event_indicators: root.unsigned("numberOfEventIndicators")?,
        fmi_version,
        ..ModelDescription::default()
    };

    let mut co_simulation = None;
    let mut model_variables = None;
    for child in &root.children {
        match child.name.as_str() {
            "ModelExchange" => md.model_exchange = Some(read_model_exchange(child, warnings)?),
            "CoSimulation" => co_simulation = Some(read_co_simulation(child, warnings)?),
            "UnitDefinitions" => md.unit_definitions = read_units(child, warnings)?,
            "TypeDefinitions" => md.type_definitions = read_type_definitions(child, warnings)?,
            "LogCategories" => md.log_categories = read_log_categories(child, warnings)?,
            "DefaultExperiment" => {
                child.warn_unknown_attributes(
                    &["startTime", "stopTime", "tolerance", "stepSize"],
                    warnings,
                );
                md.default_experiment = Some(DefaultExperiment {
                    start_time: child.real("startTime")?,
                    stop_time: child.real("stopTime")?,
                    tolerance: child.real("tolerance")?,
                    step_size: child.real("stepSize")?,
                });
            }
            "VendorAnnotations" => {
                md.vendor_annotations = child
                    .children
                    .iter()
                    .filter(|tool| tool.name == "Tool")
                    .filter_map(|tool| tool.string("name"))
                    .collect();
            }
            "ModelVariables" => model_variables = Some(read_model_variables(child, warnings)?),
            "ModelStructure" => md.model_structure = read_model_structure(child, warnings)?,
            _ => warn_unknown_element(root, child, warnings),
        }
    }
    md.co_simulation = co_simulation.ok_or(ModelDescriptionError::NoCoSimulation)?;
    md.model_variables = model_variables
        .ok_or_else(|| ModelDescriptionError::Invalid("no <ModelVariables> element".to_string()))?;
    check_consistency(&md, warnings)?;
    Ok(md)
}

fn read_source_files(element: &Element, warnings: &mut Vec<String>) -> Vec<String> {
    let mut files = Vec::new();
    for child in &element.children {
        if child.name == "SourceFiles" {
            files.extend(
                child
                    .children
                    .iter()
                    .filter(|f| f.name == "File")
                    .filter_map(|f| f.string("name")),
            );
        } else {
            warn_unknown_element(element, child, warnings);
        }
    }
    files
}

fn read_co_simulation(element: &Element, warnings: &mut Vec<String>) -> Result<CoSimulation> {
    element.warn_unknown_attributes(
        &[
            "modelIdentifier",
            "needsExecutionTool",
            "canHandleVariableCommunicationStepSize",
            "canInterpolateInputs",
            "maxOutputDerivativeOrder",
            "canRunAsynchronuously",
            "canBeInstantiatedOnlyOncePerProcess",
            "canNotUseMemoryManagementFunctions",
            "canGetAndSetFMUstate",
            "canSerializeFMUstate",
            "providesDirectionalDerivative",
        ],
        warnings,
    );
    Ok(CoSimulation {
        model_identifier: element.required("modelIdentifier")?,
        needs_execution_tool: element.flag("needsExecutionTool")?,
        can_handle_variable_communication_step_size: element
            .flag("canHandleVariableCommunicationStepSize")?,
        can_interpolate_inputs: element.flag("canInterpolateInputs")?,
        max_output_derivative_order: element.unsigned("maxOutputDerivativeOrder")?.unwrap_or(0),
        can_run_asynchronuously: element.flag("canRunAsynchronuously")?,
        can_be_instantiated_only_once_per_process: element
            .flag("canBeInstantiatedOnlyOncePerProcess")?,
        can_not_use_memory_management_functions: element
            .flag("canNotUseMemoryManagementFunctions")?,
        can_get_and_set_fmu_state: element.flag("canGetAndSetFMUstate")?,
        can_serialize_fmu_state: element.flag("canSerializeFMUstate")?,
        provides_directional_derivative: element.flag("providesDirectionalDerivative")?,
        source_files: read_source_files(element, warnings),
    })
}

fn read_model_exchange(element: &Element, warnings: &mut Vec<String>) -> Result<ModelExchange> {
    element.warn_unknown_attributes(
        &[
            "modelIdentifier",
            "needsExecutionTool",
            "completedIntegratorStepNotNeeded",
            "canBeInstantiatedOnlyOncePerProcess",
            "canNotUseMemoryManagementFunctions",
            "canGetAndSetFMUstate",
            "canSerializeFMUstate",
            "providesDirectionalDerivative",
        ],
        warnings,
    );
    Ok(ModelExchange {
        model_identifier: element.required("modelIdentifier")?,
        needs_execution_tool: element.flag("needsExecutionTool")?,
        completed_integrator_step_not_needed: element.flag("completedIntegratorStepNotNeeded")?,
        can_be_instantiated_only_once_per_process: element
            .flag("canBeInstantiatedOnlyOncePerProcess")?,
        can_not_use_memory_management_functions: element
            .flag("canNotUseMemoryManagementFunctions")?,
        can_get_and_set_fmu_state: element.flag("canGetAndSetFMUstate")?,
        can_serialize_fmu_state: element.flag("canSerializeFMUstate")?,
        provides_directional_derivative: element.flag("providesDirectionalDerivative")?,
        source_files: read_source_files(element, warnings),
    })
}

fn read_units(element: &Element, warnings: &mut Vec<String>) -> Result<Vec<Unit>> {
    let mut units = Vec::new();
    for unit in &element.children {
        if unit.name != "Unit" {
            warn_unknown_element(element, unit, warnings);
            continue;
        }
        unit.warn_unknown_attributes(&["name"], warnings);
        let mut definition = Unit {
            name: unit.required("name")?,
            ..Unit::default()
        };
        for child in &unit.children {
            match child.name.as_str() {
                "BaseUnit" => {
                    child.warn_unknown_attributes(
                        &[
                            "kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset",
                        ],
                        warnings,
                    );
                    let exponent = |key| child.integer(key).map(|v| v.unwrap_or(0));
                    definition.base_unit = Some(BaseUnit {
                        kg: exponent("kg")?,
                        m: exponent("m")?,
                        s: exponent("s")?,
                        a: exponent("A")?,
                        k: exponent("K")?,
                        mol: exponent("mol")?,
                        cd: exponent("cd")?,
                        rad: exponent("rad")?,
                        factor: child.real("factor")?.unwrap_or(1.0),
                        offset: child.real("offset")?.unwrap_or(0.0),
                    });
                }
                "DisplayUnit" => {
                    child.warn_unknown_attributes(&["name", "factor", "offset"], warnings);
                    definition.display_units.push(DisplayUnit {
                        name: child.required("name")?,
                        factor: child.real("factor")?.unwrap_or(1.0),
                        offset: child.real("offset")?.unwrap_or(0.0),
                    });
                }
                _ => warn_unknown_element(unit, child, warnings),
            }
        }
        units.push(definition);
    }
    Ok(units)
}

const REAL_ATTRIBUTES: [&str; 8] = [
    "quantity",
    "unit",
    "displayUnit",
    "relativeQuantity",
    "min",
    "max",
    "nominal",
    "unbounded",
];

fn read_real_attributes(element: &Element) -> Result<RealAttributes> {
    Ok(RealAttributes {
        quantity: element.string("quantity"),
        unit: element.string("unit"),
        display_unit: element.string("displayUnit"),
        relative_quantity: element.boolean("relativeQuantity")?,
        min: element.real("min")?,
        max: element.real("max")?,
        nominal: element.real("nominal")?,
        unbounded: element.boolean("unbounded")?,
    })
}

fn read_integer_attributes(element: &Element) -> Result<IntegerAttributes> {
    Ok(IntegerAttributes {
        quantity: element.string("quantity"),
        min: element.integer("min")?,
        max: element.integer("max")?,
    })
}

fn read_type_definitions(element: &Element, warnings: &mut Vec<String>) -> Result<Vec<SimpleType>> {
    let mut types = Vec::new();
    for simple_type in &element.children {
        if simple_type.name != "SimpleType" {
            warn_unknown_element(element, simple_type, warnings);
            continue;
        }
        simple_type.warn_unknown_attributes(&["name", "description"], warnings);
        let name = simple_type.required("name")?;
        let mut kind = None;
        for child in &simple_type.children {
            let this = match child.name.as_str() {
                "Real" => {
                    child.warn_unknown_attributes(&REAL_ATTRIBUTES, warnings);
                    SimpleTypeKind::Real(read_real_attributes(child)?)
                }
                "Integer" => {
                    child.warn_unknown_attributes(&["quantity", "min", "max"], warnings);
                    SimpleTypeKind::Integer(read_integer_attributes(child)?)
                }
                "Boolean" => SimpleTypeKind::Boolean,
                "String" => SimpleTypeKind::String,
                "Enumeration" => {
                    child.warn_unknown_attributes(&["quantity"], warnings);
                    let mut items = Vec::new();
                    for item in &child.children {
                        if item.name != "Item" {
                            warn_unknown_element(child, item, warnings);
                            continue;
                        }
                        item.warn_unknown_attributes(&["name", "value", "description"], warnings);
                        items.push(EnumerationItem {
                            name: item.required("name")?,
                            value: item.integer("value")?.ok_or(
                                ModelDescriptionError::MissingAttribute {
                                    element: item.label(),
                                    attribute: "value",
                                },
                            )?,
                            description: item.string("description"),
                        });
                    }
                    SimpleTypeKind::Enumeration {
                        quantity: child.string("quantity"),
                        items,
                    }
                }
                _ => {
                    warn_unknown_element(simple_type, child, warnings);
                    continue;
                }
            };
            if kind.replace(this).is_some() {
                return Err(ModelDescriptionError::Invalid(format!(
                    "<SimpleType name=\"{name}\"> has more than one type element"
                )));
            }
        }
        let kind = kind.ok_or_else(|| {
            ModelDescriptionError::Invalid(format!(
                "<SimpleType name=\"{name}\"> has no Real, Integer, Boolean, String or Enumeration"
            ))
        })?;
        types.push(SimpleType {
            description: simple_type.string("description"),
            name,
            kind,
        });
    }
    Ok(types)
}

fn read_log_categories(element: &Element, warnings: &mut Vec<String>) -> Result<Vec<LogCategory>> {
    let mut categories = Vec::new();
    for category in &element.children {
        if category.name != "Category" {
            warn_unknown_element(element, category, warnings);
            continue;
        }
        category.warn_unknown_attributes(&["name", "description"], warnings);
        categories.push(LogCategory {
            name: category.required("name")?,
            description: category.string("description"),
        });
    }
    Ok(categories)
}

fn read_model_variables(
    element: &Element,
    warnings: &mut Vec<String>,
) -> Result<Vec<ScalarVariable>> {
    let mut variables = Vec::new();
    for variable in &element.children {
        if variable.name != "ScalarVariable" {
            warn_unknown_element(element, variable, warnings);
            continue;
        }
        variables.push(read_scalar_variable(variable, warnings)?);
    }
    Ok(variables)
}

fn read_scalar_variable(element: &Element, warnings: &mut Vec<String>) -> Result<ScalarVariable> {
    element.warn_unknown_attributes(
        &[
            "name",
            "valueReference",
            "description",
            "causality",
            "variability",
            "initial",
            "canHandleMultipleSetPerTimeInstant",
        ],
        warnings,
    );
    let name = element.required("name")?;
    let value_reference =
        element
            .unsigned("valueReference")?
            .ok_or(ModelDescriptionError::MissingAttribute {
                element: element.label(),
                attribute: "valueReference",
            })?;
    let causality = element
        .choice(
            "causality",
            &[
                ("parameter", Causality::Parameter),
                ("calculatedParameter", Causality::CalculatedParameter),
                ("input", Causality::Input),
                ("output", Causality::Output),
                ("local", Causality::Local),
                ("independent", Causality::Independent),
            ],
            "a causality of FMI 2.0",
        )?
        .unwrap_or(Causality::Local);
    let variability = element
        .choice(
            "variability",
            &[
                ("constant", Variability::Constant),
                ("fixed", Variability::Fixed),
                ("tunable", Variability::Tunable),
                ("discrete", Variability::Discrete),
                ("continuous", Variability::Continuous),
            ],
            "a variability of FMI 2.0",
        )?
        .unwrap_or(Variability::Continuous);
    let initial_written = element.choice(
        "initial",
        &[
            ("exact", Initial::Exact),
            ("approx", Initial::Approx),
            ("calculated", Initial::Calculated),
        ],
        "exact, approx or calculated",
    )?;
    let initial = initial_written.or_else(|| default_initial(causality, variability));

    let mut kind = None;
    for child in &element.children {
        let this = read_variable_kind(child, &name, warnings)
            .map_err(|e| within(e, &format!("variable \"{name}\"")))?;
        let Some(this) = this else { continue };
        if kind.replace(this).is_some() {
            return Err(ModelDescriptionError::Invalid(format!(
                "variable \"{name}\" has more than one type element"
            )));
        }
    }
    let kind = kind.ok_or_else(|| {
        ModelDescriptionError::Invalid(format!(
            "variable \"{name}\" has no Real, Integer, Boolean, String or Enumeration element"
        ))
    })?;
    Ok(ScalarVariable {
        description: element.string("description"),
        can_handle_multiple_set_per_time_instant: element
            .boolean("canHandleMultipleSetPerTimeInstant")?,
        name,
        value_reference,
        causality,
        variability,
        initial,
        initial_given: initial_written.is_some(),
        kind,
    })
}

/// Says where an attribute error of a child element is: `<Real> of variable "x"`.
fn within(error: ModelDescriptionError, context: &str) -> ModelDescriptionError {
    match error {
        ModelDescriptionError::MissingAttribute { element, attribute } => {
            ModelDescriptionError::MissingAttribute {
                element: format!("{element}> of <{context}"),
                attribute,
            }
        }
        ModelDescriptionError::InvalidAttribute {
            element,
            attribute,
            value,
            expected,
        } => ModelDescriptionError::InvalidAttribute {
            element: format!("{element}> of <{context}"),
            attribute,
            value,
            expected,
        },
        other => other,
    }
}

/// The type element (Real, Integer, ...) of a variable; `None` for Annotations and unknowns.
fn read_variable_kind(
    child: &Element,
    name: &str,
    warnings: &mut Vec<String>,
) -> Result<Option<VariableKind>> {
    Ok(Some(match child.name.as_str() {
        "Real" => {
            let mut known = REAL_ATTRIBUTES.to_vec();
            known.extend(["declaredType", "start", "derivative", "reinit"]);
            child.warn_unknown_attributes(&known, warnings);
            VariableKind::Real {
                declared_type: child.string("declaredType"),
                attributes: read_real_attributes(child)?,
                start: child.real("start")?,
                derivative: child.unsigned("derivative")?,
                reinit: child.flag("reinit")?,
            }
        }
        "Integer" => {
            child.warn_unknown_attributes(
                &["declaredType", "quantity", "min", "max", "start"],
                warnings,
            );
            VariableKind::Integer {
                declared_type: child.string("declaredType"),
                attributes: read_integer_attributes(child)?,
                start: child.integer("start")?,
            }
        }
        "Boolean" => {
            child.warn_unknown_attributes(&["declaredType", "start"], warnings);
            VariableKind::Boolean {
                declared_type: child.string("declaredType"),
                start: child.boolean("start")?,
            }
        }
        "String" => {
            child.warn_unknown_attributes(&["declaredType", "start"], warnings);
            VariableKind::String {
                declared_type: child.string("declaredType"),
                start: child.string("start"),
            }
        }
        "Enumeration" => {
            child.warn_unknown_attributes(
                &["declaredType", "quantity", "min", "max", "start"],
                warnings,
            );
            VariableKind::Enumeration {
                declared_type: child.required("declaredType")?,
                quantity: child.string("quantity"),
                min: child.integer("min")?,
                max: child.integer("max")?,
                start: child.integer("start")?,
            }
        }
        "Annotations" => return Ok(None),
        _ => {
            warnings.push(format!(
                "ignored unknown element <{}> in variable \"{name}\"",
                child.name
            ));
            return Ok(None);
        }
    }))
}

/// The default of `initial` (FMI 2.0 §2.2.7, the table of causality × variability).
fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    use Causality as C;
    use Variability as V;
    match (variability, causality) {
        (V::Constant, C::Output | C::Local) => Some(Initial::Exact),
        (V::Fixed | V::Tunable, C::Parameter) => Some(Initial::Exact),
        (V::Fixed | V::Tunable, C::CalculatedParameter | C::Local) => Some(Initial::Calculated),
        (V::Discrete | V::Continuous, C::Input) => None,
        (V::Discrete | V::Continuous, C::Output | C::Local) => Some(Initial::Calculated),
        _ => None,
    }
}

fn read_model_structure(element: &Element, warnings: &mut Vec<String>) -> Result<ModelStructure> {
    let mut structure = ModelStructure::default();
    for child in &element.children {
        let list = match child.name.as_str() {
            "Outputs" => &mut structure.outputs,
            "Derivatives" => &mut structure.derivatives,
            "InitialUnknowns" => &mut structure.initial_unknowns,
            _ => {
                warn_unknown_element(element, child, warnings);
                continue;
            }
        };
        for unknown in &child.children {
            if unknown.name != "Unknown" {
                warn_unknown_element(child, unknown, warnings);
                continue;
            }
            unknown
                .warn_unknown_attributes(&["index", "dependencies", "dependenciesKind"], warnings);
            let index =
                unknown
                    .unsigned("index")?
                    .ok_or(ModelDescriptionError::MissingAttribute {
                        element: format!("Unknown in {}", child.name),
                        attribute: "index",
                    })?;
            let dependencies_kind = match unknown.attribute("dependenciesKind") {
                None => None,
                Some(text) => Some(
                    text.split_whitespace()
                        .map(|kind| match kind {
                            "dependent" => Ok(DependencyKind::Dependent),
                            "constant" => Ok(DependencyKind::Constant),
                            "fixed" => Ok(DependencyKind::Fixed),
                            "tunable" => Ok(DependencyKind::Tunable),
                            "discrete" => Ok(DependencyKind::Discrete),
                            _ => Err(ModelDescriptionError::InvalidAttribute {
                                element: format!("Unknown index=\"{index}\" in {}", child.name),
                                attribute: "dependenciesKind".to_string(),
                                value: text.to_string(),
                                expected: "a list of dependent, constant, fixed, tunable, discrete",
                            }),
                        })
                        .collect::<Result<Vec<_>>>()?,
                ),
            };
            list.push(Unknown {
                index,
                dependencies: unknown.index_list("dependencies")?,
                dependencies_kind,
            });
        }
    }
    Ok(structure)
}

/// Cross-references: declared types must exist (a master cannot guess them); duplicate names
/// and out-of-range ModelStructure indices are only warned about.
fn check_consistency(md: &ModelDescription, warnings: &mut Vec<String>) -> Result<()> {
    let mut seen: HashMap<&str, usize> = HashMap::new();
    for variable in &md.model_variables {
        if seen.insert(&variable.name, 0).is_some() {
            warnings.push(format!(
                "variable name \"{}\" appears more than once; the first is used",
                variable.name
            ));
        }
        if let Some(declared) = variable.declared_type() {
            let Some(simple_type) = md.simple_type(declared) else {
                return Err(ModelDescriptionError::Invalid(format!(
                    "variable \"{}\" has declaredType=\"{declared}\", which is not defined",
                    variable.name
                )));
            };
            let matches = matches!(
                (&variable.kind, &simple_type.kind),
                (VariableKind::Real { .. }, SimpleTypeKind::Real(_))
                    | (VariableKind::Integer { .. }, SimpleTypeKind::Integer(_))
                    | (VariableKind::Boolean { .. }, SimpleTypeKind::Boolean)
                    | (VariableKind::String { .. }, SimpleTypeKind::String)
                    | (
                        VariableKind::Enumeration { .. },
                        SimpleTypeKind::Enumeration { .. }
                    )
            );
            if !matches {
                return Err(ModelDescriptionError::Invalid(format!(
                    "variable \"{}\" is not of the kind of its declaredType \"{declared}\"",
                    variable.name
                )));
            }
        }
    }
    let n = md.model_variables.len() as u64;
    let structure = &md.model_structure;
    for (list, label) in [
        (&structure.outputs, "Outputs"),
        (&structure.derivatives, "Derivatives"),
        (&structure.initial_unknowns, "InitialUnknowns"),
    ] {
        for unknown in list {
            let indices = std::iter::once(unknown.index)
                .chain(unknown.dependencies.iter().flatten().copied());
            for index in indices {
                if index == 0 || u64::from(index) > n {
                    warnings.push(format!(
                        "ModelStructure/{label}: index {index} is not a variable (1..={n})"
                    ));
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Sample" guid="{1234}"
    description="d" generationTool="hand" variableNamingConvention="structured"
    numberOfEventIndicators="0" futureAttribute="x">
  <CoSimulation modelIdentifier="Sample" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="false" maxOutputDerivativeOrder="1">
    <SourceFiles><File name="a.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Speed"><Real quantity="Velocity" unit="m/s" min="0"/></SimpleType>
    <SimpleType name="Roughness"><Enumeration>
      <Item name="smooth" value="1"/><Item name="german_low" value="2" description="low"/>
    </Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories><Category name="logAll" description="everything"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="1e-3"/>
  <VendorAnnotations><Tool name="Acme"><deep><deeper a="1"/></deep></Tool></VendorAnnotations>
  <FutureElement/>
  <ModelVariables>
    <ScalarVariable name="v" valueReference="0" causality="parameter" variability="fixed">
      <Real declaredType="Speed" start="12.5" nominal="10" max="INF"/>
      <Annotations><Tool name="Acme"/></Annotations>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="1" causality="parameter" variability="fixed">
      <Enumeration declaredType="Roughness" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="n" valueReference="2" causality="parameter" variability="fixed">
      <Integer start="-3" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="on" valueReference="3" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="s" valueReference="4" causality="parameter" variability="fixed">
      <String start="a &amp; b"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="5" causality="output" initial="exact">
      <Real start="1" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="6">
      <Real derivative="6"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="7" causality="input"><Real start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="6" dependencies="" /></Outputs>
    <Derivatives><Unknown index="7" dependencies="6 8" dependenciesKind="dependent fixed"/></Derivatives>
    <InitialUnknowns><Unknown index="6"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn reads_every_part() {
        let md = parse(SAMPLE.as_bytes()).unwrap();
        assert_eq!(md.model_name, "Sample");
        assert_eq!(md.guid, "{1234}");
        assert_eq!(
            md.variable_naming_convention,
            VariableNamingConvention::Structured
        );
        assert!(md.co_simulation.can_handle_variable_communication_step_size);
        assert_eq!(md.co_simulation.max_output_derivative_order, 1);
        assert_eq!(md.co_simulation.source_files, vec!["a.c"]);
        let unit = md.unit("m/s").unwrap();
        assert_eq!(unit.base_unit.as_ref().unwrap().s, -1);
        assert_eq!(unit.display_units[0].factor, 3.6);
        assert_eq!(md.log_categories[0].name, "logAll");
        assert_eq!(
            md.default_experiment.as_ref().unwrap().step_size,
            Some(1e-3)
        );
        assert_eq!(md.vendor_annotations, vec!["Acme"]);
        assert_eq!(md.model_variables.len(), 8);

        let v = md.variable("v").unwrap();
        assert_eq!(md.unit_of(v), Some("m/s"));
        let VariableKind::Real {
            start, attributes, ..
        } = &v.kind
        else {
            panic!("v is Real")
        };
        assert_eq!(*start, Some(12.5));
        assert_eq!(attributes.nominal, Some(10.0));
        assert_eq!(attributes.max, Some(f64::INFINITY));
        assert_eq!(v.initial, Some(Initial::Exact));

        let r = md.variable("r").unwrap();
        let items = md.enumeration_items(r).unwrap();
        assert_eq!(items[1].name, "german_low");
        assert_eq!(items[1].value, 2);
        assert_eq!(md.variable("s").unwrap().start_text().unwrap(), "a & b");
        assert_eq!(md.variable("x").unwrap().causality, Causality::Output);
        assert!(md.variable("x").unwrap().initial_given);
        assert_eq!(
            md.variable("der(x)").unwrap().initial,
            Some(Initial::Calculated)
        );
        assert_eq!(md.variable("u").unwrap().initial, None);

        let derivative = &md.model_structure.derivatives[0];
        assert_eq!(derivative.dependencies, Some(vec![6, 8]));
        assert_eq!(
            derivative.dependencies_kind,
            Some(vec![DependencyKind::Dependent, DependencyKind::Fixed])
        );
        assert_eq!(md.model_structure.outputs[0].dependencies, Some(vec![]));
        assert_eq!(md.model_structure.initial_unknowns[0].dependencies, None);
    }

    #[test]
    fn unknown_parts_are_warnings() {
        let md = parse(SAMPLE.as_bytes()).unwrap();
        let all = md.warnings.join("\n");
        assert!(all.contains("futureAttribute"), "{all}");
        assert!(all.contains("<FutureElement>"), "{all}");
        // Vendor annotations are tolerated silently: they are allowed by the standard.
        assert!(!all.contains("deep"), "{all}");
    }

    #[test]
    fn refusals_name_the_problem() {
        let error = parse(b"not xml at all <").unwrap_err();
        assert!(matches!(error, ModelDescriptionError::NotXml(_)), "{error}");

        let v1 = SAMPLE.replace("fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"");
        assert_eq!(
            parse(v1.as_bytes()).unwrap_err(),
            ModelDescriptionError::WrongFmiVersion("1.0".into())
        );

        let start = SAMPLE.find("<CoSimulation").unwrap();
        let end = SAMPLE.find("</CoSimulation>").unwrap() + "</CoSimulation>".len();
        let me = format!("{}{}", &SAMPLE[..start], &SAMPLE[end..]);
        assert_eq!(
            parse(me.as_bytes()).unwrap_err(),
            ModelDescriptionError::NoCoSimulation
        );

        let bad = SAMPLE.replace("start=\"-3\"", "start=\"three\"");
        let error = parse(bad.as_bytes()).unwrap_err().to_string();
        assert!(
            error.contains("\"n\"") && error.contains("three"),
            "{error}"
        );

        let undeclared = SAMPLE.replace("declaredType=\"Speed\"", "declaredType=\"Nope\"");
        assert!(parse(undeclared.as_bytes()).is_err());

        let truncated = &SAMPLE[..SAMPLE.len() / 2];
        assert!(parse(truncated.as_bytes()).is_err());
    }

    #[test]
    fn arbitrary_bytes_do_not_panic() {
        // Every prefix and a few byte flips of a valid file: errors are fine, panics are not.
        let bytes = SAMPLE.as_bytes();
        for end in (0..bytes.len()).step_by(7) {
            let _ = parse(&bytes[..end]);
        }
        for position in (0..bytes.len()).step_by(13) {
            let mut flipped = bytes.to_vec();
            flipped[position] ^= 0xA5;
            let _ = parse(&flipped);
        }
        let deep = "<a>".repeat(100_000);
        assert!(parse(deep.as_bytes()).is_err());
    }
}
