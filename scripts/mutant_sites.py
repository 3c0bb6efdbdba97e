"""Every generated mutant of a C++ source tree: the sites of a few standard kinds, found on the syntax
tree that libclang (Debian's python3-clang-14) gives, each with the edits that make it.

Kinds (one mutant per site and kind unless said):
  aor  an arithmetic operator swapped: + and -, * and / (builtin arithmetic operands only)
  cor  a compound assignment swapped: += and -=, *= and /=
  ror  a comparison moved: < to <=, <= to <, > to >=, >= to >, == to !=, != to ==
  lcr  && and || swapped
  crp  a constant off by one (an integer n: n + 1, and n - 1 where n > 0) or by a factor (a
       floating constant x: 2 x; 0 becomes 1); true and false swapped
  neg  a branch negated: the condition of an if or of a ?: taken in reverse; a ! taken away
  sgn  a sign flipped: a unary minus taken away

Sites are looked for only inside function bodies that are not constexpr (a mutant switched at run
time cannot sit in a constant expression), and not in macro bodies. A mutant is a dict:
  name   "file:line:col:kind:from~to", stable while the line does not move
  file   the path relative to the tree, start/end the byte span it replaces, edits [(at, to, text)]
  form   "ternary" (the mutated span replaces the original) or "negate" (the span's truth reversed)
"""
import hashlib
import json
import os

import clang.cindex as ci

K = ci.CursorKind
ARITH = {ci.TypeKind.BOOL, ci.TypeKind.CHAR_U, ci.TypeKind.UCHAR, ci.TypeKind.CHAR_S, ci.TypeKind.SCHAR,
         ci.TypeKind.USHORT, ci.TypeKind.UINT, ci.TypeKind.ULONG, ci.TypeKind.ULONGLONG, ci.TypeKind.SHORT,
         ci.TypeKind.INT, ci.TypeKind.LONG, ci.TypeKind.LONGLONG, ci.TypeKind.FLOAT, ci.TypeKind.DOUBLE,
         ci.TypeKind.LONGDOUBLE}
SWAP = {"aor": {"+": "-", "-": "+", "*": "/", "/": "*"},
        "cor": {"+=": "-=", "-=": "+=", "*=": "/=", "/=": "*="},
        "ror": {"<": "<=", "<=": "<", ">": ">=", ">=": ">", "==": "!=", "!=": "=="},
        "lcr": {"&&": "||", "||": "&&"}}
FUNCTIONS = {K.FUNCTION_DECL, K.CXX_METHOD, K.CONSTRUCTOR, K.DESTRUCTOR, K.CONVERSION_FUNCTION,
             K.FUNCTION_TEMPLATE, K.LAMBDA_EXPR}
NOT_HERE = {K.STATIC_ASSERT, K.PARM_DECL, K.TEMPLATE_NON_TYPE_PARAMETER, K.CASE_STMT, K.ENUM_DECL}


def arithmetic(cursor):
    return cursor.type.get_canonical().kind in ARITH


def is_constexpr(cursor):
    """A function or variable declared constexpr or consteval (the tokens before its body or '=')."""
    for t in cursor.get_tokens():
        if t.spelling in ("{", "=", ";"):
            return False
        if t.spelling in ("constexpr", "consteval"):
            return True
    return False


class Sites:
    """Walks one translation unit and keeps the sites that lie in the files it is asked about."""

    def __init__(self, root, wanted):
        self.root, self.wanted, self.found = root, wanted, {}
        self.bounds = set()  # the hashes of the literals that are array bounds
        self.text = {}

    def rel(self, cursor):
        f = cursor.extent.start.file
        if f is None:
            return None
        path = os.path.realpath(f.name)
        rel = os.path.relpath(path, self.root)
        return rel if rel in self.wanted else None

    def source(self, rel):
        if rel not in self.text:
            with open(os.path.join(self.root, rel), "rb") as f:
                self.text[rel] = f.read()
        return self.text[rel]

    def add(self, rel, cursor, kind, frm, to, start, end, edits, form="ternary"):
        loc = cursor.extent.start
        name = f"{rel}:{loc.line}:{loc.column}:{kind}:{frm}~{to}"
        self.found[name] = {"name": name, "file": rel, "line": loc.line, "kind": kind, "start": start,
                            "end": end, "edits": edits, "form": form, "from": frm, "to": to}

    def walk(self, cursor, in_body=False):
        for child in cursor.get_children():
            f = child.extent.start.file
            if f is not None and not os.path.realpath(f.name).startswith(self.root + "/"):
                continue  # a system header: nothing of ours inside
            try:
                kind = child.kind
            except ValueError:  # a cursor kind newer than these bindings know
                continue
            if kind in NOT_HERE:
                continue
            if kind in FUNCTIONS:
                body = not is_constexpr(child)
                self.walk(child, body)
                continue
            if kind == K.VAR_DECL and is_constexpr(child):
                continue
            if kind == K.VAR_DECL and child.type.get_canonical().kind == ci.TypeKind.CONSTANTARRAY:
                # An array's bound is a constant expression: only its initialiser holds sites.
                self.bounds.update(g.hash for g in child.get_children() if g.kind == K.INTEGER_LITERAL)
            if in_body:
                rel = self.rel(child)
                if rel is not None:
                    self.visit(rel, child)
            self.walk(child, in_body)

    def span(self, rel, cursor):
        """The byte span of a cursor, or None where it does not lie wholly in this file's text (a macro)."""
        s, e = cursor.extent.start, cursor.extent.end
        if s.file is None or e.file is None or s.file.name != e.file.name or e.offset <= s.offset:
            return None
        toks = [t.spelling for t in cursor.get_tokens()]
        text = self.source(rel)[s.offset:e.offset].decode("utf-8", "replace")
        return (s.offset, e.offset) if "".join(text.split()) == "".join("".join(toks).split()) else None

    def visit(self, rel, c):
        k = c.kind
        if k in (K.BINARY_OPERATOR, K.COMPOUND_ASSIGNMENT_OPERATOR):
            self.binary(rel, c)
        elif k == K.UNARY_OPERATOR:
            self.unary(rel, c)
        elif k in (K.INTEGER_LITERAL, K.FLOATING_LITERAL, K.CXX_BOOL_LITERAL_EXPR):
            self.literal(rel, c)
        elif k in (K.IF_STMT, K.CONDITIONAL_OPERATOR):
            self.condition(rel, c)

    def binary(self, rel, c):
        kids = list(c.get_children())
        whole = self.span(rel, c)
        if len(kids) != 2 or whole is None or not all(arithmetic(x) or x.type.get_canonical().kind == ci.TypeKind.ENUM for x in kids):
            return
        left, right = self.span(rel, kids[0]), self.span(rel, kids[1])
        if left is None or right is None:
            return
        op = self.source(rel)[left[1]:right[0]].decode().strip()
        at = self.source(rel).index(op.encode(), left[1])
        for kind, table in SWAP.items():
            if op in table and (kind != "cor") == (c.kind == K.BINARY_OPERATOR):
                if kind != "ror" and not all(arithmetic(x) for x in kids + [c]):
                    continue
                edits = [(whole[0], whole[0], "(("), (left[1], left[1], ")"), (at, at + len(op), table[op]),
                         (right[0], right[0], "("), (whole[1], whole[1], "))")]
                if kind == "cor":
                    edits = [(at, at + len(op), table[op])]
                self.add(rel, c, kind, op, table[op], whole[0], whole[1], edits)

    def unary(self, rel, c):
        whole = self.span(rel, c)
        toks = [t.spelling for t in c.get_tokens()]
        if whole is None or not toks:
            return
        if toks[0] == "-" and arithmetic(c):
            self.add(rel, c, "sgn", "-", "+", whole[0], whole[1], [(whole[0], whole[0] + 1, "+")])
        elif toks[0] == "!":
            self.add(rel, c, "neg", "!", "", whole[0], whole[1], [], form="negate")

    def literal(self, rel, c):
        if c.hash in self.bounds:
            return
        whole = self.span(rel, c)
        if whole is None:
            return
        text = self.source(rel)[whole[0]:whole[1]].decode()
        if c.kind == K.CXX_BOOL_LITERAL_EXPR:
            to = "false" if text == "true" else "true"
            self.add(rel, c, "crp", text, to, whole[0], whole[1], [(whole[0], whole[1], to)])
            return
        digits = text.rstrip("uUlLfF")
        suffix = text[len(digits):]
        if c.kind == K.INTEGER_LITERAL:
            try:
                n = int(digits.replace("'", ""), 0)
            except ValueError:
                return
            for m in ([n + 1] + ([n - 1] if n > 0 else [])):
                self.add(rel, c, "crp", text, f"{m}{suffix}", whole[0], whole[1], [(whole[0], whole[1], f"{m}{suffix}")])
        else:
            try:
                x = float(digits.replace("'", ""))
            except ValueError:
                return
            to = repr(2 * x if x != 0 else 1.0)
            self.add(rel, c, "crp", text, to + suffix, whole[0], whole[1], [(whole[0], whole[1], to + suffix)])

    def condition(self, rel, c):
        toks = [t.spelling for t in c.get_tokens()][:2]
        if toks == ["if", "constexpr"]:
            return
        kids = list(c.get_children())
        if not kids or kids[0].kind in (K.VAR_DECL, K.DECL_STMT):
            return
        cond = self.span(rel, kids[0])
        if cond is None:
            return
        self.add(rel, kids[0], "neg", "cond", "!cond", cond[0], cond[1], [], form="negate")


def translation_units(build_dir, root, folders):
    with open(os.path.join(build_dir, "compile_commands.json")) as f:
        commands = json.load(f)
    for entry in commands:
        rel = os.path.relpath(os.path.realpath(entry["file"]), root)
        if any(rel.startswith(d + "/") for d in folders):
            args = [a for a in entry["command"].split()[1:] if a not in ("-c",)]
            out = args.index("-o") if "-o" in args else None
            if out is not None:
                del args[out:out + 2]
            yield rel, [a for a in args if not a.endswith(entry["file"])]


def generate(root, build_dir, folders):
    """Every mutant of the sources under folders (relative to root), sorted by name."""
    wanted = set()
    for d in folders:
        for base, _, names in os.walk(os.path.join(root, d)):
            for n in names:
                if n.endswith((".cpp", ".h")):
                    wanted.add(os.path.relpath(os.path.join(base, n), root))
    sites = Sites(root, wanted)
    index = ci.Index.create()
    for rel, args in translation_units(build_dir, root, folders):
        tu = index.parse(os.path.join(root, rel), args=args + ["-Wno-everything"])
        sites.walk(tu.cursor)
    return [sites.found[k] for k in sorted(sites.found)]


def tree_hash(root, folders):
    h = hashlib.sha256()
    for d in folders:
        for base, _, names in sorted(os.walk(os.path.join(root, d))):
            for n in sorted(names):
                if n.endswith((".cpp", ".h")):
                    with open(os.path.join(base, n), "rb") as f:
                        h.update(n.encode() + f.read())
    return h.hexdigest()[:16]
