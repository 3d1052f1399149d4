"""The FMI-LS-BUS files of the packaged FMI 3.0 FMUs (issue #27).

Every FMI 3.0 FMU in $FMU_DIR (default target/fmu) that declares a bus
terminal carries

- ``terminalsAndIcons/terminalsAndIcons.xml``, valid against the FMI 3.0
  schema ``fmi3TerminalsAndIcons.xsd`` (the copy fmpy ships, identical to the
  fmi-standard v3.0.2 one but for the copyright year), and
- ``extra/org.fmi-standard.fmi-ls-bus/fmi-ls-manifest.xml``, valid against the
  FMI-LS-BUS 1.0.0 schema ``fmi3LayeredStandardBusManifest.xsd`` (vendored
  unchanged in tests/schema/fmi-ls-bus-1.0.0/, see the README there), whose
  import of ``fmi3LayeredStandardManifest.xsd`` is resolved to fmpy's copy
  (no network).

Each terminal is checked against the FMU's modelDescription.xml as the
FMI-LS-BUS 1.0 text asks (§4.3 "Variables", §4.4.1 "Bus Terminal"): the four
members by memberName, variableKind ``signal``, the variables' types,
causalities, clocks and the CAN MIME type, the nested Configuration terminal,
no variable in two terminals. The packaged files equal the golden copies in
modelDescription/golden/<id>/ (the Rust side checks its rendering against the
same files), and fmpy's validation of the FMU is clean.

An FMU without a terminal must carry neither file and no Binary variable of an
FMI-LS-BUS MIME type (a bus variable without its terminal fails here), and the
FMUs of ``EXPECTED_BUS_FMUS`` must carry a terminal: the list grows as the
controller and the plant get theirs. FMI 2.0 FMUs carry neither file.
"""

from __future__ import annotations

import sys
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import pytest
from fmpy.validation import validate_fmu
from lxml import etree

from conftest import REPO_ROOT, locate_fmu_dir

# The FMI 3.0 FMUs that must have an FMI-LS-BUS terminal. Add the controller
# and the plant once theirs exist.
EXPECTED_BUS_FMUS = ["ClockedGain", "BlindGraspController", "HandObjectPlant"]

TERMINALS_PATH = "terminalsAndIcons/terminalsAndIcons.xml"
MANIFEST_PATH = "extra/org.fmi-standard.fmi-ls-bus/fmi-ls-manifest.xml"
CAN_MIME = 'application/org.fmi-standard.fmi-ls-bus.can; version="1.0.0"'
LS_BUS_MIME_PREFIX = "application/org.fmi-standard.fmi-ls-bus."
FMI_LS_NS = "http://fmi-standard.org/fmi-ls-manifest"
# fixed by fmi3LayeredStandardBusManifest.xsd; libxml2 does not enforce `fixed`
# on attribute uses by reference, so the test checks the values itself
LS_BUS_NAME = "org.fmi-standard.fmi-ls-bus"
LS_BUS_DESCRIPTION = (
    "Layered Standard for the simulation of bus communication on a Physical Signal "
    "Abstraction or Network Abstraction based level."
)
GENERIC_MANIFEST_URL = (
    "https://raw.githubusercontent.com/modelica/fmi-standard/v3.0.2/schema/"
    "fmi3LayeredStandardManifest.xsd"
)
LS_BUS_XSD = REPO_ROOT / "tests" / "schema" / "fmi-ls-bus-1.0.0" / "fmi3LayeredStandardBusManifest.xsd"
GOLDEN = REPO_ROOT / "modelDescription" / "golden"
TIME_BASED = {"constant", "fixed", "tunable", "changing", "countdown"}


def fmpy_fmi3_schema_dir() -> Path:
    import fmpy

    d = Path(fmpy.__file__).resolve().parent / "schema" / "fmi3"
    assert (d / "fmi3TerminalsAndIcons.xsd").is_file(), f"fmpy ships no FMI 3.0 schema in {d}"
    return d


class _LocalSchemas(etree.Resolver):
    """Resolves the LS-BUS schema's import of the generic manifest schema to
    fmpy's copy; nothing is fetched."""

    def resolve(self, url, pubid, context):
        if url == GENERIC_MANIFEST_URL:
            return self.resolve_filename(
                str(fmpy_fmi3_schema_dir() / "fmi3LayeredStandardManifest.xsd"), context
            )
        return None


@pytest.fixture(scope="module")
def terminals_schema() -> etree.XMLSchema:
    return etree.XMLSchema(etree.parse(str(fmpy_fmi3_schema_dir() / "fmi3TerminalsAndIcons.xsd")))


@pytest.fixture(scope="module")
def manifest_schema() -> etree.XMLSchema:
    parser = etree.XMLParser(no_network=True)
    parser.resolvers.add(_LocalSchemas())
    return etree.XMLSchema(etree.parse(str(LS_BUS_XSD), parser))


def fmi3_fmus() -> list[Path]:
    d = locate_fmu_dir()
    return sorted(d.glob("*.fmu")) if d.is_dir() else []


def read(fmu: Path, name: str) -> bytes | None:
    with zipfile.ZipFile(fmu) as z:
        return z.read(name) if name in z.namelist() else None


def model_variables(fmu: Path) -> dict[str, ElementTree.Element]:
    md = read(fmu, "modelDescription.xml")
    assert md is not None, f"{fmu.name}: no modelDescription.xml"
    root = ElementTree.fromstring(md)
    assert root.get("fmiVersion", "").startswith("3."), f"{fmu.name} is not an FMI 3.0 FMU"
    return {v.get("name"): v for v in root.find("ModelVariables")}


def validate(schema: etree.XMLSchema, text: bytes, what: str) -> None:
    doc = etree.fromstring(text)
    if not schema.validate(doc):
        pytest.fail(f"{what} is not valid:\n" + "\n".join(str(e) for e in schema.error_log))


def terminal_problems(terminals_xml: bytes, variables: dict[str, ElementTree.Element]) -> list[str]:
    """What the FMI-LS-BUS 1.0 text forbids in the network terminals, checked
    against the model description's variables; [] when all is well."""
    problems: list[str] = []
    root = ElementTree.fromstring(terminals_xml)
    if root.tag != "fmiTerminalsAndIcons" or root.get("fmiVersion") != "3.0":
        problems.append(f"root {root.tag} fmiVersion={root.get('fmiVersion')!r}")
    terminals = root.findall("Terminals/Terminal")
    network = [t for t in terminals if t.get("terminalKind") == "org.fmi-ls-bus.network-terminal"]
    if not network:
        problems.append("no Terminal of terminalKind org.fmi-ls-bus.network-terminal")
    names = [t.get("name") for t in network]
    if len(set(names)) != len(names):
        problems.append(f"terminal names not distinct (one terminal per network): {names}")
    owner: dict[str, str] = {}

    def use(variable: str, where: str) -> None:
        if variable in owner:
            problems.append(f"{where}: variable {variable!r} is already used by {owner[variable]}")
        owner[variable] = where

    def vr(name: str) -> str | None:
        v = variables.get(name)
        return None if v is None else v.get("valueReference")

    for t in network:
        tn = t.get("name")
        if t.get("matchingRule") != "org.fmi-ls-bus.transceiver":
            problems.append(f"{tn}: matchingRule {t.get('matchingRule')!r}")
        members = {}
        for m in t.findall("TerminalMemberVariable"):
            members[m.get("memberName")] = m.get("variableName")
            use(m.get("variableName"), f"{tn}.{m.get('memberName')}")
            if m.get("variableKind") != "signal":
                problems.append(f"{tn}.{m.get('memberName')}: variableKind {m.get('variableKind')!r}")
        if sorted(members) != ["Rx_Clock", "Rx_Data", "Tx_Clock", "Tx_Data"] or len(
            t.findall("TerminalMemberVariable")
        ) != 4:
            problems.append(f"{tn}: members {sorted(members)}, want Rx_Clock, Rx_Data, Tx_Clock, Tx_Data")
            continue
        v = {m: variables.get(name) for m, name in members.items()}
        for m, var in v.items():
            if var is None:
                problems.append(f"{tn}.{m}: no variable {members[m]!r} in modelDescription.xml")
        if any(var is None for var in v.values()):
            continue
        rx_c, tx_c, rx_d, tx_d = v["Rx_Clock"], v["Tx_Clock"], v["Rx_Data"], v["Tx_Data"]
        if not (
            rx_c.tag == "Clock"
            and rx_c.get("causality") == "input"
            and rx_c.get("intervalVariability") == "triggered"
        ):
            problems.append(f"{tn}.Rx_Clock: {rx_c.tag} {dict(rx_c.attrib)} is not a triggered input Clock")
        tx_ok = tx_c.tag == "Clock" and (
            (tx_c.get("causality") == "output" and tx_c.get("intervalVariability") == "triggered")
            or (tx_c.get("causality") == "input" and tx_c.get("intervalVariability") in TIME_BASED)
        )
        if not tx_ok:
            problems.append(
                f"{tn}.Tx_Clock: {tx_c.tag} {dict(tx_c.attrib)} is neither a triggered output "
                "Clock nor a time-based input Clock"
            )
        for m, var, causality, clock in [
            ("Rx_Data", rx_d, "input", members["Rx_Clock"]),
            ("Tx_Data", tx_d, "output", members["Tx_Clock"]),
        ]:
            if var.tag != "Binary" or var.get("causality") != causality:
                problems.append(f"{tn}.{m}: {var.tag} causality={var.get('causality')}, want Binary {causality}")
            if var.find("Dimension") is not None:
                problems.append(f"{tn}.{m}: an array, want a scalar")
            if var.get("mimeType") != CAN_MIME:
                problems.append(f"{tn}.{m}: mimeType {var.get('mimeType')!r}, want {CAN_MIME!r}")
            if (var.get("clocks") or "").split() != [vr(clock)]:
                problems.append(f"{tn}.{m}: clocks={var.get('clocks')!r}, want {vr(clock)!r} ({clock})")
        configs = t.findall("Terminal")
        for c in configs:
            if (
                c.get("name") != "Configuration"
                or c.get("terminalKind") != "org.fmi-ls-bus.network-terminal.configuration"
                or c.get("matchingRule") != "bus"
            ):
                problems.append(f"{tn}: nested terminal {dict(c.attrib)} is not the Configuration terminal")
            for m in c.findall("TerminalMemberVariable"):
                use(m.get("variableName"), f"{tn}.Configuration.{m.get('memberName')}")
                if m.get("memberName") != "BusNotifications":
                    problems.append(
                        f"{tn}.Configuration: member {m.get('memberName')!r}, the CAN configuration "
                        "member is BusNotifications"
                    )
                    continue
                p = variables.get(m.get("variableName"))
                if (
                    p is None
                    or p.tag != "Boolean"
                    or p.get("causality") != "parameter"
                    or p.get("variability") != "fixed"
                ):
                    problems.append(
                        f"{tn}.Configuration.BusNotifications: {m.get('variableName')!r} is not a "
                        "fixed Boolean parameter"
                    )
        if len(configs) > 1:
            problems.append(f"{tn}: {len(configs)} nested terminals, at most one Configuration")
    return problems


def test_the_fixture_and_the_expected_fmus_carry_a_bus_terminal(fmu_dir: Path):
    missing = []
    for model_identifier in EXPECTED_BUS_FMUS:
        fmu = fmu_dir / f"{model_identifier}.fmu"
        if not fmu.is_file():
            missing.append(f"{fmu.name} is not packaged")
        elif read(fmu, TERMINALS_PATH) is None or read(fmu, MANIFEST_PATH) is None:
            missing.append(f"{fmu.name} has no {TERMINALS_PATH} or no {MANIFEST_PATH}")
    assert not missing, "\n".join(missing)
    with_terminals = [p.stem for p in fmi3_fmus() if read(p, TERMINALS_PATH) is not None]
    assert "ClockedGain" in with_terminals, with_terminals


@pytest.mark.parametrize("fmu", fmi3_fmus(), ids=lambda p: p.stem)
def test_bus_files(fmu: Path, terminals_schema, manifest_schema):
    terminals = read(fmu, TERMINALS_PATH)
    manifest = read(fmu, MANIFEST_PATH)
    variables = model_variables(fmu)
    if terminals is None:
        bus_vars = [
            n for n, v in variables.items() if (v.get("mimeType") or "").startswith(LS_BUS_MIME_PREFIX)
        ]
        assert not bus_vars, f"{fmu.name}: FMI-LS-BUS variables {bus_vars} but no {TERMINALS_PATH}"
        assert manifest is None, f"{fmu.name}: {MANIFEST_PATH} without {TERMINALS_PATH}"
        assert fmu.stem not in EXPECTED_BUS_FMUS, f"{fmu.name} must carry a bus terminal"
        return
    assert manifest is not None, f"{fmu.name}: {TERMINALS_PATH} without {MANIFEST_PATH}"
    validate(terminals_schema, terminals, f"{fmu.name}: {TERMINALS_PATH}")
    validate(manifest_schema, manifest, f"{fmu.name}: {MANIFEST_PATH}")
    m = etree.fromstring(manifest)
    assert m.tag == "fmiLayeredStandardManifest"
    assert m.get(f"{{{FMI_LS_NS}}}fmi-ls-name") == LS_BUS_NAME
    assert m.get(f"{{{FMI_LS_NS}}}fmi-ls-version") == "1.0.0"
    assert m.get(f"{{{FMI_LS_NS}}}fmi-ls-description") == LS_BUS_DESCRIPTION
    assert m.get("isBusSimulationFMU") == "false"
    problems = terminal_problems(terminals, variables)
    assert problems == [], f"{fmu.name}:\n" + "\n".join(problems)
    for path, text in [(TERMINALS_PATH, terminals), (MANIFEST_PATH, manifest)]:
        golden = GOLDEN / fmu.stem / path
        assert golden.is_file(), f"no golden copy {golden} (UPDATE_GOLDEN=1 cargo test of the FMU's golden test)"
        assert text == golden.read_bytes(), f"{fmu.name}: {path} differs from {golden}"
    fmpy_problems = validate_fmu(str(fmu))
    assert fmpy_problems == [], "\n".join(fmpy_problems)


def test_fmi2_fmus_carry_no_ls_bus_files(fmu_dir: Path):
    fmi2 = sorted((fmu_dir / "fmi2").glob("*.fmu"))
    assert fmi2, f"no FMI 2.0 FMU in {fmu_dir / 'fmi2'}"
    for fmu in fmi2:
        with zipfile.ZipFile(fmu) as z:
            names = z.namelist()
        assert TERMINALS_PATH not in names and MANIFEST_PATH not in names, fmu.name
        assert not any(n.startswith("extra/org.fmi-standard.fmi-ls-bus") for n in names), fmu.name


def _fixture_terminals() -> tuple[bytes, dict[str, ElementTree.Element]]:
    fmu = locate_fmu_dir() / "ClockedGain.fmu"
    if not fmu.is_file():
        pytest.fail(f"{fmu} is missing: run `cargo xtask fmu`")
    terminals = read(fmu, TERMINALS_PATH)
    assert terminals is not None, f"{fmu.name} has no {TERMINALS_PATH}"
    return terminals, model_variables(fmu)


def _mutated(xml: bytes, old: str, new: str) -> bytes:
    text = xml.decode()
    assert old in text, old
    return text.replace(old, new, 1).encode()


@pytest.mark.parametrize(
    "old,new,expected",
    [
        ('memberName="Rx_Data"', 'memberName="RxData"', "members"),
        ('variableName="CAN.Rx_Data"', 'variableName="CAN.Rx_Datum"', "no variable 'CAN.Rx_Datum'"),
        ('variableName="CAN.Tx_Data"', 'variableName="CAN.Rx_Data"', "already used"),
        ('variableName="CAN.Rx_Clock"', 'variableName="CAN.Tx_Clock"', "not a triggered input Clock"),
        ('matchingRule="org.fmi-ls-bus.transceiver"', 'matchingRule="bus"', "matchingRule 'bus'"),
        ('variableKind="signal"', 'variableKind="parameter"', "variableKind 'parameter'"),
        ('name="Configuration"', 'name="Config"', "is not the Configuration terminal"),
        ('variableName="CAN.BusNotification"', 'variableName="gain"', "is not a fixed Boolean parameter"),
        ('memberName="BusNotifications"', 'memberName="BusNotification"', "member is BusNotifications"),
    ],
)
def test_the_terminal_check_finds_what_is_wrong(old, new, expected):
    # the check of test_bus_files must fail on a broken terminal
    terminals, variables = _fixture_terminals()
    assert terminal_problems(terminals, variables) == []
    problems = terminal_problems(_mutated(terminals, old, new), variables)
    assert any(expected in p for p in problems), problems


def test_the_terminal_check_reads_the_model_description():
    terminals, variables = _fixture_terminals()
    rx = variables["CAN.Rx_Data"]
    rx.set("mimeType", "application/octet-stream")
    assert any("mimeType 'application/octet-stream'" in p for p in terminal_problems(terminals, variables))
    rx.set("mimeType", CAN_MIME)
    rx.set("clocks", variables["CAN.Tx_Clock"].get("valueReference"))
    assert any("Rx_Data: clocks=" in p for p in terminal_problems(terminals, variables))


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-v"]))
