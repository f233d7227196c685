"""The packaged Linux binaries load on every maintained glibc: the highest GLIBC_ symbol
version that binaries/linux64/<id>.so needs is at most $GLIBC_BASELINE (2.17, manylinux2014),
read from the ELF version-needs with pyelftools.
"""

import os
import zipfile

from elftools.elf.elffile import ELFFile

from cablerobot_host import runs as cablehost

BASELINE = tuple(int(p) for p in os.environ.get("GLIBC_BASELINE", "2.17").split("."))

#: the libraries every glibc system has; anything else (libstdc++, libssl, ...) would be a
#: dependency the .fmu does not carry
BASE_LIBRARIES = {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "librt.so.1",
                  "libgcc_s.so.1", "ld-linux-x86-64.so.2"}


def version_key(name):
    """GLIBC_2.3.4 -> (2, 3, 4)."""
    return tuple(int(p) for p in name.split("_", 1)[1].split("."))


def glibc_needs(path):
    """[(version, symbol)] of every undefined dynamic symbol bound to a GLIBC_ version, and
    the DT_NEEDED libraries."""
    with open(path, "rb") as f:
        elf = ELFFile(f)
        verneed = elf.get_section_by_name(".gnu.version_r")
        versym = elf.get_section_by_name(".gnu.version")
        dynsym = elf.get_section_by_name(".dynsym")
        dynamic = elf.get_section_by_name(".dynamic")
        assert verneed and versym and dynsym and dynamic, f"{path}: no dynamic version sections"
        names = {}
        for _, auxes in verneed.iter_versions():
            for aux in auxes:
                names[aux["vna_other"]] = aux.name
        needs = []
        for i, sym in enumerate(dynsym.iter_symbols()):
            if sym["st_shndx"] != "SHN_UNDEF" or not sym.name:
                continue
            version = names.get(versym.get_symbol(i)["ndx"])
            if version and version.startswith("GLIBC_"):
                needs.append((version, sym.name))
        needed = [t.needed for t in dynamic.iter_tags() if t.entry.d_tag == "DT_NEEDED"]
    return needs, needed


def test_packaged_so_needs_at_most_the_glibc_baseline(packaged):
    ident, root = packaged
    so = root / "binaries" / "linux64" / f"{ident}.so"
    assert so.is_file(), f"the .fmu has no binaries/linux64/{ident}.so"
    needs, _ = glibc_needs(so)
    # the parse saw the symbols: a library that calls libc binds dozens of them to versions
    assert len(needs) > 20, f"{so.name}: only {len(needs)} GLIBC_ symbols read: {needs}"
    worst = max(needs, key=lambda n: version_key(n[0]))
    above = sorted({f"{s}@{v}" for v, s in needs if version_key(v) > BASELINE})
    base = ".".join(map(str, BASELINE))
    assert not above, (f"{so.name} needs {worst[0]} (above the GLIBC_{base} baseline) for: "
                       + ", ".join(above))
    print(f"{so.name}: highest {worst[0]} ({worst[1]}), {len(needs)} versioned symbols")


def test_packaged_so_links_only_libraries_every_glibc_system_has(packaged):
    ident, root = packaged
    _, needed = glibc_needs(root / "binaries" / "linux64" / f"{ident}.so")
    assert "libc.so.6" in needed, needed
    extra = sorted(set(needed) - BASE_LIBRARIES)
    assert not extra, f"{ident}.so needs libraries outside glibc and libgcc: {extra}"


def test_both_models_carry_the_same_linux_and_windows_binaries():
    """One library serves both models: the two .fmu files hold the same bytes per platform."""
    blobs = {}
    for fmu in (cablehost.robot_fmu(), cablehost.ship_fmu(), cablehost.vessel_fmu()):
        with zipfile.ZipFile(cablehost.require(fmu)) as z:
            for name in z.namelist():
                if name.startswith("binaries/"):
                    platform = name.split("/")[1]
                    blobs.setdefault(platform, set()).add(z.read(name))
    assert set(blobs) == {"linux64", "win64"}, f"platform folders: {sorted(blobs)}"
    for platform, variants in blobs.items():
        assert len(variants) == 1, f"{platform}: the models carry different binaries"
