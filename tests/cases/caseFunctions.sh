# Shared by the case tests: environment, a scratch copy of a tutorial, checks.
set -u
. "$MSPH_PROJECT_DIR/etc/bashrc"
PYTHON=/usr/bin/python3

# scratchCase TUTORIAL: copies tutorials/TUTORIAL to a fresh directory and cd's there.
scratchCase() {
    scratch=$(mktemp -d "${TMPDIR:-/tmp}/msphCase.XXXXXX")
    trap 'rm -rf "$scratch"' EXIT
    cp -r "$MSPH_PROJECT_DIR/tutorials/$1" "$scratch/case"
    cd "$scratch/case" || exit 1
    ./Allclean > /dev/null 2>&1 || true
}

fail() {
    echo "FAILED: $*" >&2
    exit 1
}
