#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Keeps a `dtf experiment` folder's finished designs in a small folder that can be committed, and puts them
# back, so that an experiment longer than a machine's life (hours of designs, on machines that do not last)
# goes on where it stopped. A finished design is kept without its race logs, which are most of its size
# (about 1.5 MB a race loop): its result, controller, settings, learning record (iterations.jsonl), timing
# and cost (cost.json, counted from the race logs when the design finished) are what the results, tables,
# figures and replays read. Its mission.json is left out when it is the bundled mission's file, byte for
# byte, and put back from it; the paths into MISSIONS_DIR that a design records (its mission, the manual
# baseline's folder) are kept as MISSIONS_DIR was given, so that no machine's folders land in the
# repository. Designs not finished, or finished without cost.json (by a version before it: resuming the
# experiment writes it) stay behind; a restored experiment runs them again.
#
#   bash scripts/experiment-archive.sh save OUT ARCHIVE [MISSIONS_DIR]      (MISSIONS_DIR: default missions)
#   bash scripts/experiment-archive.sh restore ARCHIVE OUT [MISSIONS_DIR]
set -euo pipefail
kept=(settings.json result.json controller.json iterations.jsonl timing.json cost.json)
# The mission a finished design's result.json names ("mission": "AB").
mission_of() { sed -n 's/^  "mission": "\(.*\)",$/\1/p' "$1/result.json"; }

case "${1:-}" in
save)
    out=$2 archive=$3 missions=${4:-missions}
    [[ -f "$out/protocol.json" ]] || { echo "experiment-archive: $out: no protocol.json, not an experiment" >&2; exit 1; }
    mkdir -p "$archive"
    missionsAbs=$(cd "$missions" && pwd)
    missionsPattern=$(printf '%s' "$missionsAbs" | sed 's/[][\\.*^$|]/\\&/g') # as a sed pattern
    cp "$out/protocol.json" "$archive/protocol.json"
    saved=0 skipped=0
    while IFS= read -r result; do
        folder=$(dirname "$result")
        rel=${folder#"$out"/}
        if [[ ! -f "$folder/cost.json" ]]; then
            echo "experiment-archive: $folder: no cost.json (resume the experiment to write it); not kept" >&2
            skipped=$((skipped + 1))
            continue
        fi
        mkdir -p "$archive/$rel"
        for f in "${kept[@]}"; do
            [[ -f "$folder/$f" ]] && cp "$folder/$f" "$archive/$rel/$f"
        done
        # Paths into MISSIONS_DIR (the mission file, the manual baseline's folder and the note naming it)
        # as MISSIONS_DIR was given, not as this machine's absolute path.
        for f in settings.json result.json controller.json; do
            sed -i "s|\([\"(]\)$missionsPattern/|\1$missions/|g" "$archive/$rel/$f"
        done
        if ! cmp -s "$folder/mission.json" "$missions/$(mission_of "$folder").json"; then
            cp "$folder/mission.json" "$archive/$rel/mission.json"
        fi
        saved=$((saved + 1))
    done < <(find "$out/runs" -name result.json | sort)
    echo "experiment-archive: kept $saved finished designs of $out in $archive ($skipped left behind)" >&2
    ;;
restore)
    archive=$2 out=$3 missions=${4:-missions}
    [[ -f "$archive/protocol.json" ]] || { echo "experiment-archive: $archive: no protocol.json, not an archive" >&2; exit 1; }
    if [[ -f "$out/protocol.json" ]] && ! cmp -s "$archive/protocol.json" "$out/protocol.json"; then
        echo "experiment-archive: $out is an experiment of other settings than $archive" >&2
        exit 1
    fi
    mkdir -p "$out"
    cp -n "$archive/protocol.json" "$out/protocol.json"
    restored=0
    while IFS= read -r result; do
        folder=$(dirname "$result")
        rel=${folder#"$archive"/}
        [[ -f "$out/$rel/result.json" ]] && continue
        rm -rf "${out:?}/$rel" # a design begun here and not finished: the archive's is finished
        mkdir -p "$out/$rel"
        cp "$folder"/* "$out/$rel/"
        if [[ ! -f "$out/$rel/mission.json" ]]; then
            cp "$missions/$(mission_of "$folder").json" "$out/$rel/mission.json"
        fi
        restored=$((restored + 1))
    done < <(find "$archive/runs" -name result.json 2>/dev/null | sort)
    echo "experiment-archive: restored $restored finished designs from $archive into $out" >&2
    ;;
*)
    sed -n '5,17s/^# \{0,1\}//p' "$0" >&2
    exit 2
    ;;
esac
