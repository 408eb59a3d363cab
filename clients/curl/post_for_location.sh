# Sourced by the submitting scripts of this folder: post_for_location PATH FILE posts the JSON
# document FILE to $URL$PATH and prints the Location of what it created; on an error it prints
# the problem document to stderr and exits 1.
post_for_location() {
  local body location
  body="$(mktemp)"
  if location="$(curl -sS --fail-with-body "${TOKEN_ARGS[@]}" -X POST \
      -H "Content-Type: application/json" --data-binary "@$2" -o "$body" \
      -w '%header{location}' "$URL$1")"; then
    rm -f "$body"
    echo "$location"
  else
    cat "$body" >&2
    echo >&2
    rm -f "$body"
    exit 1
  fi
}
