#!/usr/bin/python3
"""Prints a workbook as JSON, as a spreadsheet user would read it: for each worksheet its name,
its header row and its rows, a number cell as a JSON number, a text cell as a string, an empty
cell as null, and whether the header row is frozen. Reads with openpyxl (Debian's
python3-openpyxl), independently of the library that wrote the file.

    read_xlsx.py WORKBOOK.xlsx
"""
import json
import sys

import openpyxl


def main():
    book = openpyxl.load_workbook(sys.argv[1], read_only=False)
    sheets = []
    for ws in book.worksheets:
        rows = [list(r) for r in ws.iter_rows(values_only=True)]
        for r in rows:
            for i, v in enumerate(r):
                if v is not None and not isinstance(v, (int, float, str)):
                    raise SystemExit(f"{ws.title}: a cell of type {type(v).__name__}: {v!r}")
        sheets.append({
            "name": ws.title,
            "header": rows[0] if rows else [],
            "header_bold": all(c.font.b for c in ws[1]) if rows else False,
            "frozen": ws.freeze_panes,
            "rows": rows[1:],
        })
    json.dump(sheets, sys.stdout)


if __name__ == "__main__":
    main()
