# Checks shared by the validation scripts; sourced from the top of the repository, not run.

# Exits with the usage line if the script was given any argument.
no_arguments() {
  if [[ $# -gt 0 ]]; then
    echo "usage: $0" >&2
    exit 2
  fi
}

# Exits unless the program has been built (./build/seakeep).
need_built_seakeep() {
  if [[ ! -x build/seakeep ]]; then
    echo "$0: ./build/seakeep not found; run 'bash scripts/test.sh' first" >&2
    exit 1
  fi
}
