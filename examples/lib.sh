# Shared by the example scripts (sourced, not run): their arguments and where things are.
#   example_args NAME "$@"   sets here, root (the checkout), short (1 with --short or
#                            BUOYSCOPE_EXAMPLE_SHORT=1), out (the first other argument, default
#                            captures/examples/NAME) and bs (build/buoyscope or $BUOYSCOPE);
#                            --help prints the calling script's header comment and exits.
example_args() {
  local name="$1"
  shift
  here="$(cd "$(dirname "$0")" && pwd)"
  root="$(dirname "$here")"
  short="${BUOYSCOPE_EXAMPLE_SHORT:-0}"
  out=""
  for arg in "$@"; do
    case "$arg" in
      --short) short=1 ;;
      -h|--help) sed -n '2,/^set -euo/{/^set/d;s/^# \{0,1\}//;p}' "$0"; exit 0 ;;
      *) out="$arg" ;;
    esac
  done
  out="${out:-$root/captures/examples/$name}"
  bs="${BUOYSCOPE:-$root/build/buoyscope}"
}
