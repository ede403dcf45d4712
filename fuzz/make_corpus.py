#!/usr/bin/env python3
"""Seed corpora and dictionaries of the fuzz targets, generated from inputs/ and the
readers' sources (README "Fuzzing and sanitizers"). Nothing here is committed output:
    python3 fuzz/make_corpus.py OUT_DIR
writes OUT_DIR/corpus/<target>/seed-NNN and OUT_DIR/dict/<target>.dict.

Multi-file seeds: a deck's INCLUDE files and the files its WPROF/RPROF/WPROFL/RPROFL fields
name are appended as "$$FILE name" parts (fuzz/fuzz_support.h) and the paths in the deck
are reduced to the base name. The Manchester profile files (15 kB each) are replaced by the
small two-column test profiles in all but one seed, so most deck inputs stay short.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SMALL_WHEEL = ROOT / "tests/tsc/lateral/data/lateral_cone20_wheel.txt"
SMALL_RAIL = ROOT / "tests/tsc/lateral/data/lateral_crown_rail.txt"
PATH_FIELD = re.compile(r"(?i)(^\s*(?:INCLUDE|WPROF|RPROF|WPROFL|RPROFL)\s+|"
                        r"\b(?:WPROF|RPROF|WPROFL|RPROFL)\s*=\s*)([^\s,&$]+)", re.M)


def bundle(deck: pathlib.Path, small_profiles: bool) -> bytes:
    """The deck with its referenced files as $$FILE parts (recursively, each once)."""
    files: dict[str, bytes] = {}

    def resolve(path: pathlib.Path, text: str) -> str:
        def repl(m: re.Match) -> str:
            target = (path.parent / m.group(2)).resolve()
            if not target.is_file():
                return m.group(0)
            if small_profiles and target.suffix.lower() in (".prw", ".prr"):
                target = SMALL_WHEEL if target.suffix.lower() == ".prw" else SMALL_RAIL
            name = target.name
            if name not in files:
                files[name] = b""  # reserve (cycles)
                sub = target.read_text(errors="replace")
                if target.suffix in (".deck", ".inc"):
                    sub = resolve(target, sub)
                files[name] = sub.encode()
            return m.group(1) + name
        return PATH_FIELD.sub(repl, text)

    main = resolve(deck, deck.read_text(errors="replace")).encode()
    out = main if main.endswith(b"\n") else main + b"\n"
    for name, body in files.items():
        out += b"$$FILE " + name.encode() + b"\n" + body
        if not out.endswith(b"\n"):
            out += b"\n"
    return out


def rjust(v: str, w: int) -> str:
    return v.rjust(w)


def record(values, width=10) -> str:
    return "".join(rjust(v, width) for v in values) + "\n"


def fixed_full() -> str:  # tests/tsc/full/full_deck_test.cc FixedFullDeck
    t = "TITLE Test car\n$ fixed-column records follow\nFORMAT FIXED\n"
    t += " 2 2 3\n" + "   3   5\n"
    t += rjust("0.5", 10) + rjust("1.0", 10) + rjust("200000", 10) + "\n"
    t += rjust("80000", 7) + rjust("8.5", 7) + rjust("59500", 7) + "\n"
    t += "".join(rjust(v, 12) for v in ("7000.", "600000000", "20000.0", "1.5E4", "18.")) + "\n"
    t += rjust("1000", 10) + rjust("0.25", 10) + rjust(".5", 10) + "\n"
    t += "".join(rjust(v, 6) for v in ("T", ".F.", ".TRUE.", "t")) + "\n"
    return t


def fixed_flex() -> str:  # tests/tsc/flex/flex_deck_test.cc FixedFlexDeck
    t = "TITLE Flex car\nFORMAT FIXED\n" + " 0 1 1 0112\n" + " 1 1\n" + "   5\n"
    t += rjust("1.", 10) + rjust("50000", 10) + "\n"
    t += record(["3000000", "40.", "85.", "8.", "8.5", "34.5", "14000.", "70000."]).rstrip("\n")
    t += "\n" + "".join(rjust(v, 10) for v in ("5000.", "60000.", "25000.", "0.2", "1.E4", ".05"))
    t += rjust("10000", 9) + rjust("32.2", 10) + "\n"
    t += rjust("9.", 10) + rjust("10", 10) + rjust("850", 10) + "\n"
    t += record(["800.", "810.", "820.", "830.", "840.", "830.", "820.", "810."])
    t += rjust("800.", 10) + rjust("790.", 10) + "\n"
    t += record(["1.", "0.5", "0.", "-0.5", "-1.", "-1.", "-0.5", "0."])
    t += rjust("0.5", 10) + rjust("1.", 10) + "\n"
    t += record(["1.375", "0.1", "0.2", "0.3", "0.4"])
    t += record(["0.", "90.", "180.", "270."])
    return t


def fixed_lateral() -> str:  # tests/tsc/lateral/lateral_deck_test.cc FixedLateralDeck
    t = "TITLE Lateral test car\n$ fixed-column records follow\nFORMAT FIXED\n"
    t += record(["2", "50.", "386.0"])
    t += record(["52200000", "116.", "0.2206E+06", "27860.", "440.", "8.5", "8129."])
    t += record(["12610.", "173.", "28000.", "3385.", "0.2800E+09", "55000."])
    t += record(["127600.", "3900.", "0.2878E+08", "655200.", "85.", "4.83", "12.75", "59.5"])
    t += record(["2.1", "-1.9", "3.65", "57.54"])
    t += record(["58000.", "38200.", "0.1200E+07", "1.0E6", "520", "1.5", "150."])
    t += " 2 1\n" + "   3   5\n" + record(["0.5", "1.0", "30000"])
    t += " 2 2 2 0 0 0 2 0 2 0 0 2 0 0 0\n" + "             1   1\n" + "PRINT T\n"
    return t


def fixed_records() -> list[str]:
    """fixed_format_fuzzer inputs: READ list on line 1, then records (the TSC layouts)."""
    seeds = []
    full = fixed_full().split("FORMAT FIXED\n", 1)[1]
    seeds.append("3I2=NDF IFREQ N1;7I4#2;8F10.4#3;3F7.3=V L A2;5F12.4=W1 W2 K1 K2 RHO;"
                 "7F10.4#3;4L6=OPT1 OPT2 OPT3 PRINT\n" + full)
    seeds.append("F10.5,I10,F10.2=A N B\n" + "   1.25000        12    100.00\n")
    seeds.append("4I2,3I1=A B C D E F G;2I2=H I;7I4#1;8F10.4#2\n" +
                 fixed_flex().split("FORMAT FIXED\n", 1)[1])
    seeds.append("I10,2E10.4=N A B;8F10.4#3\n" + fixed_lateral().split("FORMAT FIXED\n", 1)[1])
    seeds.append("2X,F6.2,1X,L3=A B\n  12.50  T\n$ comment\n\n")
    seeds.append("8F10.5#20\n" + "   1.0    " * 8 + "\n" + "  15+2    " * 8 + "\n" +
                 "   1.5D3  " * 4 + "\n")
    return seeds


def dictionary(words) -> str:
    """libFuzzer dictionary: one "entry" a line, bytes outside printable ASCII as \\xNN
    (entries are str of code points < 256, e.g. "\\xef\\xbb\\xbf" for the UTF-8 BOM)."""
    def entry(word: str) -> str:
        try:
            raw = word.encode("latin-1")
        except UnicodeEncodeError:
            raw = word.encode("utf-8")
        return "".join(chr(b) if 32 <= b < 127 and b not in (34, 92) else "\\x%02x" % b
                       for b in raw)
    return "".join('"%s"\n' % entry(w) for w in sorted(set(words)) if w)


def source_words(*globs) -> set[str]:
    """Upper-case string literals (card and field names) of the readers' sources."""
    words = set()
    for g in globs:
        for f in ROOT.glob(g):
            for m in re.finditer(r'"([A-Z][A-Z0-9_]{0,15})"', f.read_text(errors="replace")):
                words.add(m.group(1))
    return words


def deck_words(decks) -> set[str]:
    words = set()
    for d in decks:
        for line in d.read_text(errors="replace").splitlines():
            tok = line.split("$")[0].split()
            if tok:
                words.add(tok[0])
            for t in tok[1:]:
                if "=" in t:
                    words.add(t.split("=")[0] + "=")
    return words


COMMON_DECK = ["TITLE ", "UNITS SI", "UNITS US", "INCLUDE ", "PARAM ", "FORMAT FIXED",
               "FORMAT FREE", "&", "$", "\"", "=", ",", "\r\n", "\r", "\xef\xbb\xbf", "1e308",
               "-0", "nan", "inf", "1e-320", "2D3", "$$FILE a.inc\n", "INCLUDE a.inc"]


def main() -> None:
    out = pathlib.Path(sys.argv[1])
    corpus = {t: [] for t in ("full_deck", "flex_deck", "lateral_deck", "half_deck",
                              "vehicle_deck", "fixed_format", "profile", "delta_r",
                              "track_spectrum", "cli_values")}
    inputs = ROOT / "inputs"
    for program in ("full", "flex", "lateral", "half"):
        for deck in sorted((inputs / program).glob("*.deck")):
            corpus[program + "_deck"].append(bundle(deck, small_profiles=True))
    corpus["full_deck"].append(fixed_full().encode())
    corpus["flex_deck"].append(fixed_flex().encode())
    corpus["lateral_deck"].append(fixed_lateral().encode())
    corpus["lateral_deck"].append(bundle(inputs / "lateral/s1002_uic60_iopt1.deck", False))
    for deck in sorted(ROOT.glob("tests/deck/data/*.deck")):
        corpus["full_deck"].append(bundle(deck, small_profiles=True))
    vehicle_decks = [d for sub in ("stability", "psd", "timesim")
                     for d in sorted((inputs / sub).glob("*.deck"))]
    for deck in vehicle_decks:
        corpus["vehicle_deck"].append(bundle(deck, small_profiles=True))
    corpus["vehicle_deck"].append(bundle(inputs / "stability/manchester_vehicle1.deck", False))
    corpus["fixed_format"] = [s.encode() for s in fixed_records()]
    # Profiles: mode byte (bit 0 SIMPACK, bit 1 rail, bit 2 linear, bits 3-4 mirror y/z).
    for f, mode in ((inputs / "contact/MBench_S1002_v3.prw", 1),
                    (inputs / "contact/MBench_UIC60_v3.prr", 3),
                    (inputs / "contact/RUIC519A.dat", 0), (inputs / "contact/SUIC519A.dat", 2),
                    (SMALL_WHEEL, 0), (SMALL_RAIL, 2), (SMALL_RAIL, 6),
                    (ROOT / "tests/tsc/lateral/data/lateral_cone40_wheel.txt", 4),
                    (ROOT / "tests/tsc/lateral/data/lateral_flat_rail.txt", 2 | 16)):
        corpus["profile"].append(bytes([mode]) + f.read_bytes())
    # Δr: mode byte (bit 3: a grid given, bits 0-2 which); dr_ce_E4.dat is one-column.
    dr = (inputs / "contact/dr_ce_E4.dat").read_bytes()
    corpus["delta_r"] += [bytes([8 | 1]) + dr, bytes([8]) + dr,
                          bytes([0]) + b"# y dr\n-5 -0.8\n-1 -0.1\n0 0\n1 0.1\n5 0.8\n",
                          bytes([0]) + b"-6.8;-1.2\n0;0\n6.8;1.2\n"]
    table = (ROOT / "tests/psd/data/power_law_per_cycle.psd").read_bytes()
    for spec in ("ERRI:high", "ERRI:low:vertical", "FRA:4", "FRA:6:alignment", "FRA-SEED003:5",
                 "FRYBA:3", "SNCF:poor", "SNCF:good", "POWER:1e-7:2", "POWER:1e-7:2:omega",
                 "ERRI:high,scale=2,lambda=1:120", "FRA:1,component=cross-level"):
        corpus["track_spectrum"].append(spec.encode() + b"\n")
    corpus["track_spectrum"].append(b"TABLE:table.psd\n" + table)
    corpus["track_spectrum"].append(b"TABLE:table.psd,component=alignment,lambda=2:50\n" + table)
    corpus["track_spectrum"].append(
        b"TABLE:table.psd\nomega_rad_per_m s_per_rad_per_m\n0.1 1e-5\n1,1e-7\n10\t1e-9\n")
    # CLI values: selector byte (0 speed, 1/2 range with/without step, 3 ramp, 4 ramp speeds,
    # 5 initial, 6 --param NAME=RANGE, 7 RANGE).
    cli = [(0, "55"), (0, "55m/s"), (0, "198km/h"), (0, "125mph"), (1, "10:120:1"),
           (1, "20mph:80mph:2"), (2, "10:120"), (3, "70:110"), (3, "70:110:30"),
           (4, "50:60:120"), (5, "WS1.Y=0.003"), (5, "car.roll=0.01"), (6, "K1=1:2:5"),
           (6, "lam=0.1:0.3:3:log"), (6, "x=1,2,3"), (7, "1e3:1e6:4:log"), (7, "2D3,.5,1.5e6")]
    corpus["cli_values"] = [bytes([sel]) + text.encode() for sel, text in cli]

    dicts = {
        "full_deck": source_words("src/tsc/full/*.cc", "src/tsc/internal/*.cc", "src/deck/*.cc")
        | deck_words(sorted((inputs / "full").glob("*"))),
        "flex_deck": source_words("src/tsc/flex/*.cc", "src/tsc/internal/*.cc", "src/deck/*.cc")
        | deck_words(sorted((inputs / "flex").glob("*"))),
        "lateral_deck": source_words("src/tsc/lateral/*.cc", "src/tsc/internal/*.cc",
                                     "src/deck/*.cc", "src/general_vehicle/profile_contact_reader.cc")
        | deck_words(sorted((inputs / "lateral").glob("*.*"))),
        "half_deck": source_words("src/tsc/half/*.cc", "src/tsc/internal/*.cc", "src/deck/*.cc")
        | deck_words(sorted((inputs / "half").glob("*"))),
        "vehicle_deck": source_words("src/general_vehicle/**/*.cc", "src/deck/*.cc")
        | deck_words(vehicle_decks + sorted((inputs / "stability").glob("*.inc"))),
    }
    for k in dicts:
        dicts[k] = set(dicts[k]) | set(COMMON_DECK)
    dicts["fixed_format"] = {"F10.4", "E10.4", "D12.5", "G8.3", "I2", "I10", "L6", "3X", "8F10.5",
                             ";", "=", "#", ".TRUE.", ".F.", "T", "15+2", "1.5D3", "$", "     "}
    dicts["profile"] = {"header.begin", "header.end", "spline.begin", "spline.end",
                        "point.begin", "point.end", "type", "version", "comment",
                        "point.dist.min", "shift.y", "shift.z", "rotate", "bound.y.min",
                        "bound.y.max", "bound.z.min", "bound.z.max", "mirror.y", "mirror.z",
                        "inversion", "units.len.f", "units.ang.f", "approx.smooth", "!", "#",
                        "%", ";", "=", "1e308", "nan", "1e-320", "\r\n", "\r"}
    dicts["delta_r"] = {"#", "%", "!", ";", ",", "\t", "1e308", "nan", "inf", "1e-320", "-0",
                        "\r\n", "\r"}
    dicts["track_spectrum"] = {"ERRI:", "FRA:", "FRA-SEED003:", "FRYBA:", "SNCF:", "TABLE:",
                               "POWER:", "low", "high", "good", "poor", "vertical", "alignment",
                               "cross-level", "crosslevel", "gauge", "scale=", "lambda=",
                               "component=", ":n", ":omega", "n_cycles_per_m s_per_cycle_per_m",
                               "omega_rad_per_m s_per_rad_per_m", "table.psd", "1e308", "nan",
                               "1e-320", "inf", ","}
    dicts["cli_values"] = {"m/s", "km/h", "mph", ":", "=", ",", ":log", "1e308", "nan", "inf",
                           "1e-320", "-0", "2D3", ".Y", ".ROLL", ".YAW", "1e9", "WS1."}
    for target, seeds in corpus.items():
        d = out / "corpus" / target
        d.mkdir(parents=True, exist_ok=True)
        for i, seed in enumerate(seeds):
            (d / ("seed-%03d" % i)).write_bytes(seed)
    (out / "dict").mkdir(parents=True, exist_ok=True)
    for target, words in dicts.items():
        (out / "dict" / (target + ".dict")).write_text(dictionary(words))
    print("corpora in %s: %s" % (out, ", ".join("%s %d" % (t, len(s)) for t, s in corpus.items())))


if __name__ == "__main__":
    main()
