# Sourced by the tools: each says what it needs, up front, instead of failing half-way through.
#   require_cmd NAME WHY          a command on PATH
#   require_dir DIR WHAT HOW      a directory, with how to get it
require_cmd() {
  command -v "$1" >/dev/null 2>&1 && return 0
  echo "$(basename "$0"): needs \`$1\` ($2), which is not on PATH" >&2
  exit 2
}
require_dir() {
  [ -d "$1" ] && return 0
  echo "$(basename "$0"): needs $2 at $1, which does not exist; $3" >&2
  exit 2
}
