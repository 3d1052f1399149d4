"""Just enough of ELF and Mach-O to check the FMUs' binaries without tools of the
build: the machine, the dynamic symbols a library exports, the glibc symbol
versions an ELF library needs (``.gnu.version_r``), and a Mach-O dylib's install
name, load commands and exported symbols.

Written from the formats' public definitions (the System V gABI and the GNU
symbol-versioning extension; Apple's ``mach-o/loader.h`` and ``nlist.h`` layouts),
for 64-bit little-endian files only, which is every binary the FMUs carry."""

from __future__ import annotations

import struct

# --- platforms of the FMUs -----------------------------------------------------------

#: FMI 3.0 tuple -> (file extension, format, machine)
PLATFORMS = {
    "x86_64-linux": ("so", "elf", "x86_64"),
    "aarch64-linux": ("so", "elf", "aarch64"),
    "x86_64-windows": ("dll", "pe", "x86_64"),
    "aarch64-darwin": ("dylib", "macho", "aarch64"),
    "x86_64-darwin": ("dylib", "macho", "x86_64"),
}
#: FMI 2.0 folder -> the FMI 3.0 tuple of the same binary
FMI2_FOLDERS = {"linux64": "x86_64-linux", "win64": "x86_64-windows", "darwin64": "x86_64-darwin"}


def machine(data: bytes) -> tuple[str, str]:
    """(format, machine) of a binary: ("elf", "x86_64"), ("macho", "aarch64"), ..."""
    if data[:4] == b"\x7fELF":
        if data[4] != 2 or data[5] != 1:
            raise ValueError("not a 64-bit little-endian ELF file")
        (e_machine,) = struct.unpack_from("<H", data, 18)
        return "elf", {62: "x86_64", 183: "aarch64"}.get(e_machine, f"elf-machine-{e_machine}")
    if data[:4] == b"\xcf\xfa\xed\xfe":
        (cputype,) = struct.unpack_from("<I", data, 4)
        return "macho", {0x01000007: "x86_64", 0x0100000C: "aarch64"}.get(cputype, hex(cputype))
    if data[:2] == b"MZ":
        (pe,) = struct.unpack_from("<I", data, 0x3C)
        if data[pe:pe + 4] != b"PE\0\0":
            raise ValueError("MZ file without a PE header")
        (m,) = struct.unpack_from("<H", data, pe + 4)
        return "pe", {0x8664: "x86_64", 0xAA64: "aarch64"}.get(m, hex(m))
    raise ValueError("neither ELF, Mach-O nor PE")


# --- ELF -------------------------------------------------------------------------------

SHT_DYNSYM = 11
SHT_GNU_VERNEED = 0x6FFFFFFE


def _elf_sections(data: bytes):
    e_shoff, = struct.unpack_from("<Q", data, 0x28)
    e_shentsize, e_shnum = struct.unpack_from("<HH", data, 0x3A)
    out = []
    for i in range(e_shnum):
        (name, typ, _flags, _addr, offset, size, link, info, _align, entsize) = struct.unpack_from(
            "<IIQQQQIIQQ", data, e_shoff + i * e_shentsize)
        out.append({"type": typ, "offset": offset, "size": size, "link": link, "info": info,
                    "entsize": entsize})
    return out


def _cstr(data: bytes, at: int) -> str:
    end = data.index(b"\0", at)
    return data[at:end].decode()


def elf_exports(data: bytes) -> set[str]:
    """Names of the defined global (or weak) dynamic symbols of an ELF library."""
    secs = _elf_sections(data)
    out = set()
    for s in secs:
        if s["type"] != SHT_DYNSYM:
            continue
        strtab = secs[s["link"]]["offset"]
        for off in range(s["offset"], s["offset"] + s["size"], s["entsize"] or 24):
            st_name, st_info, _other, st_shndx = struct.unpack_from("<IBBH", data, off)
            if st_shndx != 0 and (st_info >> 4) in (1, 2) and st_name:
                out.add(_cstr(data, strtab + st_name))
    return out


def elf_needed_versions(data: bytes) -> dict[str, set[str]]:
    """For every library an ELF file needs symbol versions of, those versions
    (``{"libc.so.6": {"GLIBC_2.2.5", ...}}``), from ``.gnu.version_r``."""
    secs = _elf_sections(data)
    out: dict[str, set[str]] = {}
    for s in secs:
        if s["type"] != SHT_GNU_VERNEED:
            continue
        strtab = secs[s["link"]]["offset"]
        off = s["offset"]
        for _ in range(s["info"]):  # sh_info: the number of Verneed entries
            _ver, cnt, file_, aux, nxt = struct.unpack_from("<HHIII", data, off)
            lib = _cstr(data, strtab + file_)
            a = off + aux
            for _ in range(cnt):
                _hash, _flags, _other, name, anext = struct.unpack_from("<IHHII", data, a)
                out.setdefault(lib, set()).add(_cstr(data, strtab + name))
                a += anext
            off += nxt
    return out


def version_key(v: str) -> tuple[int, ...]:
    """``GLIBC_2.17`` -> (2, 17)."""
    return tuple(int(x) for x in v.split("_", 1)[1].split("."))


# --- Mach-O ----------------------------------------------------------------------------

LC_SYMTAB = 0x2
LC_ID_DYLIB = 0xD
LC_LOAD_DYLIB = 0xC
LC_CODE_SIGNATURE = 0x1D
LC_RPATH = 0x8000001C


def macho_commands(data: bytes) -> list[tuple[int, int]]:
    """(cmd, offset) of every load command of a 64-bit Mach-O file."""
    ncmds, _sizeofcmds = struct.unpack_from("<II", data, 16)
    out, off = [], 32
    for _ in range(ncmds):
        cmd, size = struct.unpack_from("<II", data, off)
        out.append((cmd, off))
        off += size
    return out


def _macho_dylib_name(data: bytes, off: int) -> str:
    (name_off,) = struct.unpack_from("<I", data, off + 8)
    return _cstr(data, off + name_off)


def macho_install_name(data: bytes) -> str | None:
    for cmd, off in macho_commands(data):
        if cmd == LC_ID_DYLIB:
            return _macho_dylib_name(data, off)
    return None


def macho_load_dylibs(data: bytes) -> list[str]:
    return [_macho_dylib_name(data, off) for cmd, off in macho_commands(data) if cmd == LC_LOAD_DYLIB]


def macho_has_code_signature(data: bytes) -> bool:
    return any(cmd == LC_CODE_SIGNATURE for cmd, _ in macho_commands(data))


def macho_exports(data: bytes) -> set[str]:
    """Names of the external defined symbols in the symbol table, without the
    leading underscore of C names."""
    out = set()
    for cmd, off in macho_commands(data):
        if cmd != LC_SYMTAB:
            continue
        symoff, nsyms, stroff, _strsize = struct.unpack_from("<IIII", data, off + 8)
        for i in range(nsyms):
            n_strx, n_type, _sect, _desc, _value = struct.unpack_from("<IBBHQ", data, symoff + 16 * i)
            n_ext, n_typebits = n_type & 0x01, n_type & 0x0E
            if n_ext and n_typebits == 0x0E and not (n_type & 0xE0):  # N_SECT, not a stab
                name = _cstr(data, stroff + n_strx)
                out.add(name[1:] if name.startswith("_") else name)
    return out
