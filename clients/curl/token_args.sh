# Sourced by the scripts of this folder: TOKEN_ARGS holds the curl arguments that send the API
# token in $INDICIAL_TOKEN as "Authorization: Bearer ..." (none when it is unset or empty).
# The header is read by curl from a file descriptor, so the token stays out of the process list.
TOKEN_ARGS=()
if [[ -n "${INDICIAL_TOKEN:-}" ]]; then
  exec {INDICIAL_TOKEN_FD}< <(printf 'Authorization: Bearer %s\n' "$INDICIAL_TOKEN")
  TOKEN_ARGS=(-H "@/dev/fd/$INDICIAL_TOKEN_FD")
fi
