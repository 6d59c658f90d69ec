#!/usr/bin/env python3
"""Writes a tumble data file (the project's long or wide form) as spreadsheet programs save it
on lab PCs, for the tests that read them back (tests/cli/files_cli_test.cpp):

  semicolon.csv   Excel "CSV UTF-8" in a European locale: a UTF-8 byte-order mark, CRLF line
                  ends, ';' between fields, a decimal comma, and a notes column
  gbk.csv         Excel "CSV" on a Chinese Windows: GBK text, CRLF, a notes column (备注) with
                  Chinese text
  unicode.txt     Excel "Unicode Text": UTF-16LE with its byte-order mark, tab between fields

Usage: make_excel_files.py SOURCE.csv OUTDIR. Comment lines of the source are left out (a
spreadsheet keeps none)."""
import sys
from pathlib import Path


def rows_of(source):
    rows = []
    for line in Path(source).read_text(encoding="utf-8").splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        rows.append(line.split(","))
    return rows


def with_notes(rows, title, note):
    return [rows[0] + [title]] + [r + [note if i == 0 else ""] for i, r in enumerate(rows[1:])]


def decimal_comma(field):
    try:
        float(field)
    except ValueError:
        return field
    return field.replace(".", ",")


def main():
    source, out = sys.argv[1], Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    rows = rows_of(source)

    eu = with_notes(rows, "Notes", "operator A; head 2")
    text = "\r\n".join(";".join(decimal_comma(f) if i else f for i, f in enumerate(r))
                       if n else ";".join(r) for n, r in enumerate(eu))
    # A field holding the separator is quoted, as Excel does.
    text = text.replace("operator A; head 2", '"operator A; head 2"')
    (out / "semicolon.csv").write_bytes(b"\xef\xbb\xbf" + (text + "\r\n").encode("utf-8"))

    cn = with_notes(rows, "备注", "操作员 张三")
    text = "\r\n".join(",".join(r) for r in cn) + "\r\n"
    (out / "gbk.csv").write_bytes(text.encode("gbk"))

    text = "\r\n".join("\t".join(r) for r in rows) + "\r\n"
    (out / "unicode.txt").write_bytes(text.encode("utf-16"))  # little-endian with its BOM


if __name__ == "__main__":
    main()
