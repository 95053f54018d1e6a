#!/usr/bin/env bash
# Dead documentation references in the tracked files of a repository.
#
#   bash tests/docs/check_links.sh REPO_ROOT
#
# Checks, in every tracked .md, .cpp, .hpp, .h, .txt, .cmake, .sh, .yaml, .yml and .py file:
#  - plain mentions of a docs or bench Markdown page or of a README (as in a comment
#    "see docs/<name>.md"), resolved against the repository root first, then against the
#    folder of the file that names them; mentions that leave the repository (../shared/...)
#    are not checked;
#  - in Markdown files, every relative link target "](target)", resolved against the folder
#    of the file, as GitHub does ("/x" is the repository root).
# A "#section" after a Markdown file is checked against the GitHub anchors of its headings
# (lowercased; characters other than letters, digits, spaces, "-" and "_" dropped; spaces
# to "-"; "-1", "-2" appended to repeated headings). "](#section)" is checked in the file itself.
# Prints "file:line: names TARGET, which does not exist" for each dead one and exits 1.
set -u
root=${1:?usage: check_links.sh REPO_ROOT}
cd "$root" || exit 2
export LC_ALL=C

# Heading anchors of a Markdown file, one a line.
anchors() {
  awk '/^ ? ? ?(```|~~~)/ { fence = !fence; next }
       !fence && /^ ? ? ?#+[ \t]/ { print }' "$1" |
    sed -E 's/^[ ]*#+[ \t]+//; s/[ \t]+#+[ \t]*$//; s/[ \t]+$//' |
    sed -E 's/!?\[([^]]*)\]\([^)]*\)/\1/g' |
    { if locale -a 2>/dev/null | grep -qix 'c\.utf-\?8'; then
        LC_ALL=C.UTF-8 sed -E 's/.*/\L&/; s/[^[:alnum:] _-]//g; s/ /-/g'
      else
        sed -E 's/.*/\L&/; s/[^a-z0-9 _-]//g; s/ /-/g'
      fi; } |
    awk '{ n = seen[$0]++; print (n ? $0 "-" n : $0) }'
}

declare -A anchor_cache
has_anchor() {  # FILE ANCHOR
  local file=$1 anchor=$2
  if [[ -z ${anchor_cache[$file]+set} ]]; then
    anchor_cache[$file]=$'\n'"$(anchors "$file")"$'\n'
  fi
  [[ ${anchor_cache[$file]} == *$'\n'"$anchor"$'\n'* ]]
}

# Sets REPLY to PATH (relative to the root) with "." and ".." resolved; empty when it
# leaves the repository.
inside() {
  local part out=() IFS=/
  REPLY=
  for part in $1; do
    case $part in
      ''|.) ;;
      ..) [[ ${#out[@]} -gt 0 ]] || return 0; unset 'out[${#out[@]}-1]' ;;
      *) out+=("$part") ;;
    esac
  done
  REPLY="${out[*]}"
  [[ -n $REPLY ]] || REPLY=.
}

# Checks one reference. MODE is "link" (relative to the file) or "plain" (root, then file).
check() {  # FILE LINE MODE REF
  local file=$1 line=$2 mode=$3 ref=$4 path anchor dir cand target=
  path=${ref%%#*}
  anchor=
  [[ $ref == *#* ]] && anchor=${ref#*#}
  dir=.
  [[ $file == */* ]] && dir=${file%/*}
  if [[ -z $path ]]; then
    target=$file
  elif [[ $mode == link ]]; then
    if [[ $path == /* ]]; then inside "$path"; else inside "$dir/$path"; fi
    target=$REPLY
    [[ -n $target ]] || return 0
    [[ -e $target ]] || { printf '%s:%s: names %s, which does not exist\n' "$file" "$line" "$ref"; return; }
  else
    local candidates=() found= bases=("$path")
    [[ $path == ../* ]] || bases+=("$dir/$path")
    for cand in "${bases[@]}"; do
      inside "$cand"
      [[ -n $REPLY ]] && candidates+=("$REPLY")
    done
    [[ ${#candidates[@]} -gt 0 ]] || return 0
    for cand in "${candidates[@]}"; do
      if [[ -e $cand ]]; then found=$cand; break; fi
    done
    [[ -n $found ]] || { printf '%s:%s: names %s, which does not exist\n' "$file" "$line" "$path"; return; }
    target=$found
  fi
  if [[ -n $anchor && $target == *.md && -f $target ]] && ! has_anchor "$target" "$anchor"; then
    printf '%s:%s: names %s, whose section "#%s" does not exist\n' "$file" "$line" "$target" "$anchor"
  fi
}

name='[A-Za-z0-9_.-]'
plain="(^|[^A-Za-z0-9_./-])((\\.\\./)*($name+/)*((docs|bench)/$name+\\.md|README\\.md)(#[A-Za-z0-9_-]+)?)"

files() { git ls-files -z -- "$@" | xargs -0 -r grep -lZ '' --; }  # existing text files

report=$(
  {
    files '*.md' '*.cpp' '*.hpp' '*.h' '*.txt' '*.cmake' '*.sh' '*.yaml' '*.yml' '*.py' |
      xargs -0 -r grep -HnoE "$plain" -- | while IFS= read -r hit; do
        file=${hit%%:*}; hit=${hit#*:}
        line=${hit%%:*}; ref=${hit#*:}
        ref=${ref#[^A-Za-z0-9_./-]}
        check "$file" "$line" plain "$ref"
      done
    files '*.md' | xargs -0 -r grep -HnoE '\]\([^) ]+' -- | while IFS= read -r hit; do
      file=${hit%%:*}; hit=${hit#*:}
      line=${hit%%:*}; ref=${hit#*:}
      ref=${ref#](}
      ref=${ref#<}; ref=${ref%>}
      case $ref in *://*|mailto:*) continue ;; esac
      check "$file" "$line" link "$ref"
    done
  } | awk '!seen[$0]++'
)

if [[ -n $report ]]; then
  printf '%s\n' "$report"
  printf '%s dead documentation reference(s)\n' "$(printf '%s\n' "$report" | wc -l)"
  exit 1
fi
echo "documentation references: all resolve"
