# pack/setup.sh: the set-up that pack/demo and pack/test share (sourced, not run).
#   setup_python   .venv at the top of the repository with requirements.txt
#                  installed (pip runs only when requirements.txt changed);
#                  sets VPY to its python
#   setup_rust     cargo on PATH, a C compiler (the cc crate) and libclang
#                  (bindgen, for the FMI headers)
# On Debian as root, what is missing is installed with apt-get; elsewhere it
# says what to install and stops.
# shellcheck shell=bash

setup_die() { printf '\n%s: %s\n' "${SETUP_WHO:-pack}" "$*" >&2; exit 1; }

is_debian_root() { [ -f /etc/debian_version ] && [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; }
APT_UPDATED=0
apt_install() {
    if [ "$APT_UPDATED" = 0 ]; then
        DEBIAN_FRONTEND=noninteractive apt-get update -q
        APT_UPDATED=1
    fi
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q "$@"
}

setup_python() {
    local py=python3
    command -v "$py" >/dev/null || py=python
    command -v "$py" >/dev/null || setup_die "Python 3 not found: install Python 3.10 or newer (python3, with venv and pip) and retry"
    "$py" -c 'import sys; sys.exit(sys.version_info < (3, 10))' \
        || setup_die "Python $("$py" -c 'import sys; print(sys.version.split()[0])') is too old: 3.10 or newer is needed"
    if [ ! -x .venv/bin/python ] && [ ! -x .venv/Scripts/python.exe ]; then
        echo "creating .venv"
        if ! "$py" -m venv .venv; then
            rm -rf .venv
            is_debian_root || setup_die "'$py -m venv' failed: install the venv module (Debian/Ubuntu: sudo apt-get install python3-venv) and retry"
            local ver
            ver=$("$py" -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")')
            apt_install "python${ver}-venv" || apt_install python3-venv
            "$py" -m venv .venv
        fi
    fi
    if [ -x .venv/bin/python ]; then VPY=.venv/bin/python; else VPY=.venv/Scripts/python.exe; fi
    local stamp=.venv/.requirements.sha256 want
    want=$("$VPY" -c 'import hashlib; print(hashlib.sha256(open("requirements.txt", "rb").read()).hexdigest())')
    if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
        echo "pip install -r requirements.txt"
        "$VPY" -m pip install -q --disable-pip-version-check -r requirements.txt \
            || setup_die "pip install -r requirements.txt failed"
        echo "$want" > "$stamp"
    else
        echo "reusing .venv (requirements.txt unchanged)"
    fi
}

# libclang.so or libclang-NN.so, as bindgen looks for them; libclang-cpp.so
# (which LLVM's runtime packages bring) is another library and does not count.
have_libclang() {
    local d dirs=(/usr/lib/llvm-*/lib /usr/lib/*-linux-gnu /usr/lib64 /usr/local/lib /usr/lib
                  /opt/homebrew/opt/llvm/lib /usr/local/opt/llvm/lib
                  /Library/Developer/CommandLineTools/usr/lib)
    [ -n "${LIBCLANG_PATH:-}" ] && dirs=("$LIBCLANG_PATH" "${dirs[@]}")
    command -v llvm-config >/dev/null && dirs+=("$(llvm-config --libdir 2>/dev/null)")
    for d in "${dirs[@]}"; do
        compgen -G "$d/libclang.so*" >/dev/null && return 0
        compgen -G "$d/libclang-[0-9]*.so*" >/dev/null && return 0
        compgen -G "$d/libclang.dylib" >/dev/null && return 0
        compgen -G "$d/libclang.dll" >/dev/null && return 0
    done
    return 1
}

setup_rust() {
    command -v cargo >/dev/null || [ -x "$HOME/.cargo/bin/cargo" ] \
        || setup_die "cargo not found: install Rust (https://rustup.rs) and retry"
    command -v cargo >/dev/null || export PATH="$HOME/.cargo/bin:$PATH"
    if ! command -v cc >/dev/null && ! command -v gcc >/dev/null && ! command -v clang >/dev/null; then
        is_debian_root || setup_die "no C compiler found: install one (Debian/Ubuntu: sudo apt-get install build-essential; Fedora: sudo dnf install gcc; macOS: xcode-select --install) and retry"
        apt_install build-essential
    fi
    if have_libclang; then
        echo "libclang: found"
    elif is_debian_root; then
        echo "libclang: missing, installing libclang-dev (bindgen needs it)"
        apt_install libclang-dev || setup_die "apt-get install libclang-dev failed"
    else
        cat >&2 <<'MSG'

libclang was not found; bindgen needs it to build the FMUs. Install it and retry:
  Debian/Ubuntu:  sudo apt-get update && sudo apt-get install -y libclang-dev
  Fedora/RHEL:    sudo dnf install clang-devel
  Arch:           sudo pacman -S clang
  macOS:          xcode-select --install   (or: brew install llvm, then
                  export LIBCLANG_PATH="$(brew --prefix llvm)/lib")
  Windows:        winget install LLVM.LLVM, then set LIBCLANG_PATH=C:\Program Files\LLVM\bin
If libclang is installed somewhere unusual, set LIBCLANG_PATH to the folder that holds it.
MSG
        exit 1
    fi
}
