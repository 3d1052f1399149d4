//! model-description
FMI 3.0 modelDescription.xml schema as serde types over quick-xml.
