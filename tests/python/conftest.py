"""Session fixtures: build the FMUs once (pack/build), or take $USMCONTACT_FMU and
$USMSTATOR_FMU."""
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
# pack/fmus.py: the one FMU wrapper of the scripts and the tests
sys.path.insert(0, str(ROOT / "pack"))
from fmus import FMU  # noqa: E402
FMU_DEFAULT = ROOT / "target" / "fmu" / "USMContact.fmu"


def _zip_it_ourselves(dest):
    """Fallback while pack/build does not exist: cargo build --release and zip."""
    subprocess.run(["cargo", "build", "--release", "--lib"], cwd=ROOT, check=True)
    so = ROOT / "target" / "release" / "libusm_contact.so"
    fmu = dest / "USMContact.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(ROOT / "modelDescription.xml", "modelDescription.xml")
        z.write(so, "binaries/linux64/USMContact.so")
    return fmu


@pytest.fixture(scope="session")
def fmu_path(tmp_path_factory):
    env = os.environ.get("USMCONTACT_FMU")
    if env:
        p = Path(env)
        assert p.is_file(), f"$USMCONTACT_FMU={env} does not exist"
        return p
    build = ROOT / "pack" / "build"
    if build.is_file() and os.access(build, os.X_OK):
        subprocess.run([str(build)], cwd=ROOT, check=True)
        assert FMU_DEFAULT.is_file(), f"pack/build did not write {FMU_DEFAULT}"
        # copy, so that a concurrent rebuild cannot change the FMU under the tests
        dest = tmp_path_factory.mktemp("fmu") / "USMContact.fmu"
        shutil.copy(FMU_DEFAULT, dest)
        return dest
    return _zip_it_ourselves(tmp_path_factory.mktemp("fmu"))


@pytest.fixture(scope="session")
def model(fmu_path, tmp_path_factory):
    """The FMU extracted once per session (pack/fmus.FMU)."""
    return FMU.open(fmu_path, unzipdir=tmp_path_factory.mktemp("unzipped"))


@pytest.fixture(scope="session")
def stator_fmu(fmu_path, tmp_path_factory):
    # fmu_path (conftest) runs pack/build unless $USMCONTACT_FMU is set
    env = os.environ.get("USMSTATOR_FMU")
    p = Path(env) if env else ROOT / "target" / "fmu" / "USMStator.fmu"
    assert p.is_file(), f"{p} is missing: run pack/build"
    dest = tmp_path_factory.mktemp("stator") / "USMStator.fmu"
    shutil.copy(p, dest)
    return dest


@pytest.fixture(scope="session")
def stator(stator_fmu, tmp_path_factory):
    """USMStator extracted once per session (pack/fmus.FMU)."""
    return FMU.open(stator_fmu, unzipdir=tmp_path_factory.mktemp("stator_unzipped"))


@pytest.fixture(scope="session")
def drive_fmu(fmu_path, tmp_path_factory):
    # fmu_path (conftest) runs pack/build unless $USMCONTACT_FMU is set
    env = os.environ.get("USMDRIVE_FMU")
    p = Path(env) if env else ROOT / "target" / "fmu" / "USMDrive.fmu"
    assert p.is_file(), f"{p} is missing: run pack/build"
    dest = tmp_path_factory.mktemp("drive") / "USMDrive.fmu"
    shutil.copy(p, dest)
    return dest


@pytest.fixture(scope="session")
def usm_drive(drive_fmu, tmp_path_factory):
    """USMDrive extracted once per session (pack/fmus.FMU)."""
    return FMU.open(drive_fmu, unzipdir=tmp_path_factory.mktemp("drive_unzipped"))
