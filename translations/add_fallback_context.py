#!/usr/bin/env python3
"""Copies a .ts file, adding every message once more under the context "ug::any".

Several files of core/ and app/ translate through a file-local helper,
QCoreApplication::translate("ug::core::ProjectStore", s), called from the file's other
classes and free functions; lupdate files those messages under the class or namespace it
sees ("ug::core::Loader", "ug::cli"), so the lookup by the helper's context misses them.
The application's translator (FallbackTranslator) retries a missed lookup in "ug::any",
where a source text finds its translation whatever context lupdate gave it.

Usage: add_fallback_context.py IN.ts OUT.ts
"""
import sys
import xml.etree.ElementTree as ET

src, dst = sys.argv[1], sys.argv[2]
tree = ET.parse(src)
root = tree.getroot()
fallback = ET.SubElement(root, "context")
ET.SubElement(fallback, "name").text = "ug::any"
seen = set()
for ctx in list(root.iter("context")):
    if ctx is fallback:
        continue
    for m in ctx.iter("message"):
        t = m.find("translation")
        key = (m.findtext("source"), m.findtext("comment"), m.get("numerus"))
        if key in seen or t is None or t.get("type") in ("unfinished", "vanished", "obsolete"):
            continue
        seen.add(key)
        fallback.append(m)
tree.write(dst, encoding="utf-8", xml_declaration=True)
