#!/bin/sh
# Whole-process decode of one RelayMote capture: NetConsole's `decode` (JSON Lines and Listen hex)
# beside TinyOS 1.x's Packetizer printing what Listen prints, in one hyperfine run on the same file.
#
# usage: bench/decode-vs-tinyos.sh [MIB] [TINYOS1_DIR] [RUNS]
#   MIB          capture size in MiB (default 25), made by bench's WireCapture (1.x frames)
#   TINYOS1_DIR  TinyOS 1.x Java classes with the Listen harnesses LeanListen, DirectListen and
#                FileListen built into them (docs/PERFORMANCE.md says how); without it only
#                NetConsole is timed
#   RUNS         hyperfine runs per command (default 5)
# Needs the jars (mvn -B -q package -DskipTests) and hyperfine (apt-get install hyperfine).
# Writes bench/target/decode-vs-tinyos.md and checks that every line TinyOS prints is in ours.
set -eu
mib=${1:-25}
tinyos=${2:-}
runs=${3:-5}
root=$(cd "$(dirname "$0")/.." && pwd)
jar=$root/netconsole/target/netconsole.jar
bench=$root/bench/target/benchmarks.jar
out=$root/bench/target/decode-vs-tinyos
mkdir -p "$out"
cap=$out/capture.uart
java -cp "$bench" org.netconsole.bench.WireCapture "$cap" "$mib" tinyos1 7
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(java -version 2>&1 | head -1), load $(cut -d' ' -f1-3 /proc/loadavg)"

set -- "java -jar $jar decode $cap > $out/netconsole.jsonl" \
       "java -jar $jar decode --format hex $cap > $out/netconsole.hex"
if [ -n "$tinyos" ]; then
    set -- "$@" "java -cp $tinyos net.tinyos.packet.LeanListen $cap > $out/lean.hex 2>/dev/null" \
                "java -cp $tinyos net.tinyos.packet.DirectListen $cap > $out/direct.hex 2>/dev/null"
fi
hyperfine --warmup 1 --runs "$runs" --export-markdown "$root/bench/target/decode-vs-tinyos.md" "$@"

if [ -n "$tinyos" ]; then
    echo "TinyOS Listen's own loop (reader thread, queue, a flush per packet), once:"
    /usr/bin/time -f "  FileListen: %e s wall, %U s user, %S s system" \
        java -cp "$tinyos" FileListen "$cap" > "$out/listen.hex" 2>"$out/listen.err" || true
    tail -1 "$out/listen.err"
    for f in lean direct listen; do
        missing=$(diff "$out/$f.hex" "$out/netconsole.hex" | grep -c '^<' || true)
        extra=$(diff "$out/$f.hex" "$out/netconsole.hex" | grep -c '^>' || true)
        echo "  $f: $(wc -l < "$out/$f.hex") packets; lines TinyOS printed that decode --format hex did not: $missing;" \
             "lines only in ours (frames TinyOS lost after an escape cut by a flag): $extra"
    done
fi
