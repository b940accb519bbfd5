#!/usr/bin/env python3
"""Writes a zip of the files named, relative to a folder, the same bytes for the same files:
every entry dated 2000-01-01, mode 0644, deflated, in the order given, with no extra fields
(cmake -E tar writes the files' access and change times into each entry).

Usage: make_zip.py OUT.zip FOLDER NAME...   (NAME relative to FOLDER, stored as written)
"""
import sys
import zipfile


def main(out, folder, names):
    with zipfile.ZipFile(out, 'w') as archive:
        for name in names:
            info = zipfile.ZipInfo(name, date_time=(2000, 1, 1, 0, 0, 0))
            info.external_attr = 0o100644 << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            with open(folder + '/' + name, 'rb') as f:
                archive.writestr(info, f.read(), compresslevel=9)


if __name__ == '__main__':
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
