# Sourced by the scripts in scripts/: installs Debian packages that are missing (as root, or
# through sudo when not root). One place for the apt-get options, so every stage installs alike.
#   ensure_packages TAG PKG...   install those of PKG... that dpkg does not list as installed
#   install_packages TAG PKG...  install PKG... (for a package named by what it provides)
# TAG prefixes the one line printed when something is installed.

install_packages() {
  local tag=$1
  shift
  echo "$tag: installing $*"
  local sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "$@" >/dev/null
}

ensure_packages() {
  local tag=$1 p
  shift
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then install_packages "$tag" "${missing[@]}"; fi
}
