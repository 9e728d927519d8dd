# Sourced by the bench scripts: sets $python to an interpreter that has matplotlib (Debian's
# python3-matplotlib), trying $PYTHON, then python3 on the PATH, then the system's python3
# (a pyenv or virtualenv python3 on the PATH may lack Debian's packages).
python=
for candidate in ${PYTHON:-} python3 /usr/bin/python3; do
  if command -v "$candidate" >/dev/null 2>&1 && "$candidate" -c 'import matplotlib' 2>/dev/null; then
    python=$candidate
    break
  fi
done
if [ -z "$python" ]; then
  echo "bench: no python3 with matplotlib (Debian: apt-get install python3-matplotlib)" >&2
  exit 1
fi
