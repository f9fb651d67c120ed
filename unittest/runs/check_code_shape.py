#!/usr/bin/python3
"""The project's shape rules: no source file over 450 lines under src/, tools/ or bench/, and no
function over 60 lines (from its def or signature line to its last line; a nested function
counts in its parent too). Python functions are found by the ast module, C++ functions (.cpp,
.h) by a heuristic: comments, string and char literals and preprocessor lines are blanked, and
a brace at file, namespace, extern "C" or class scope opens a function body when the tokens
before it end a signature, ctor-initializer list included; the body ends at its matching brace.
Prints every violation and exits 1 if there is one.
Usage: check_code_shape.py ROOT [--longest N]   (--longest: also list the N longest functions)"""
import ast
import os
import re
import sys

MAX_FILE_LINES = 450
MAX_FUNCTION_LINES = 60
TREES = ("src", "tools", "bench")
CPP = (".cpp", ".h", ".hpp", ".cc", ".cxx")
TEXT = (".py", ".sh") + CPP
SKIP_DIRS = ("bench/results",)
SKIP_FILES = ("src/CSPH/README",)


def sources(root):
    """(relative path, kind) of the text sources under the checked trees: kind is "py", "cpp"
    or "" (line count only); extensionless files count when they are scripts (#!)"""
    for tree in TREES:
        for top, dirs, files in os.walk(os.path.join(root, tree)):
            rel_top = os.path.relpath(top, root)
            dirs[:] = sorted(d for d in dirs if not d.startswith(".") and d != "__pycache__"
                             and os.path.join(rel_top, d) not in SKIP_DIRS)
            for name in sorted(files):
                rel = os.path.join(rel_top, name)
                kind = source_kind(os.path.join(root, rel), name)
                if kind is not None and rel not in SKIP_FILES:
                    yield rel, kind


def source_kind(path, name):
    try:
        with open(path, "rb") as f:
            head = f.read(8192)
    except OSError:
        return None
    if b"\0" in head:    # binary
        return None
    ext = os.path.splitext(name)[1] if not name.startswith(".") else ""
    if ext == ".py":
        return "py"
    if ext in CPP:
        return "cpp"
    if ext in TEXT:
        return ""
    if not ext and head.startswith(b"#!"):
        return "py" if b"python" in head.split(b"\n", 1)[0] else ""
    return None


def count_lines(text):
    return text.count("\n") + (1 if text and not text.endswith("\n") else 0)


def python_functions(text, path):
    """(line, name, length) of every function and method, nested ones too"""
    tree = ast.parse(text, filename=path)
    found = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            found.append((node.lineno, node.name, node.end_lineno - node.lineno + 1))
    return sorted(found)


# ---------------------------------------------------------------- C++: blanking


RAW_STRING = re.compile(r'(?:u8|u|U|L)?R"([^()\\ \t\n]{0,16})\(')
CONDITIONAL = re.compile(r"#\s*(if|ifdef|ifndef|elif|else|endif)\b\s*(.*)", re.S)


def blank_cpp(text):
    """the code with comments, string and char literals and preprocessor directives replaced
    by spaces (a string becomes "" padded with spaces), newlines kept so that lines stay; of
    the branches of an #if, an #if 0 one is blanked too, and all but the first active one
    unless each leaves the braces balanced (alternative openings of a block: a compiler sees
    only one)"""
    out, i, n = [], 0, len(text)
    directives = []    # (line index, kind, condition) of #if ... #endif
    line_start = True    # only blanks so far on this line

    def blank(chunk):
        out.append(re.sub(r"[^\n]", " ", chunk))

    while i < n:
        c = text[i]
        if text.startswith(("//", "/*"), i):
            end = comment_end(text, i)
        elif line_start and c == "#":
            end = directive_end(text, i)
            found = CONDITIONAL.match(text, i, end)
            if found:
                condition = re.sub(r"/\*.*?\*/|//[^\n]*|\\\n", " ", found.group(2), flags=re.S)
                directives.append((text.count("\n", 0, i), found.group(1), condition.strip()))
        else:
            end = literal_end(text, i)
            if end is None:
                out.append(c)
                line_start = c == "\n" or (line_start and c.isspace())
                i += 1
                continue
            out.append('"')    # a literal: a quote and blanks
            blank(text[i + 1:end])
            i, line_start = end, False
            continue
        blank(text[i:end])
        i = end
    lines = "".join(out).split("\n")
    resolve_conditionals(lines, directives)
    return "\n".join(lines)


def comment_end(text, i):
    """the index past the // or /* comment at text[i] (a // comment that ends in a backslash
    goes on on the next line)"""
    if text.startswith("/*", i):
        end = text.find("*/", i + 2)
        return len(text) if end < 0 else end + 2
    end = i
    while True:
        end = text.find("\n", end)
        if end < 0:
            return len(text)
        if text[end - 1] != "\\":
            return end
        end += 1


def directive_end(text, i):
    """the end of the preprocessor directive at text[i] == '#': its line, with continuation
    lines and the comments in it"""
    n = len(text)
    while i < n and text[i] != "\n":
        if text.startswith("/*", i):
            i = comment_end(text, i)
        elif text.startswith("//", i):
            return comment_end(text, i)
        elif text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
            i += 2
        else:
            i += 1
    return i


def is_word(text, i):
    return 0 <= i < len(text) and (text[i].isalnum() or text[i] == "_")


def digit_separator(text, i):
    """whether the ' at i separates digits of a number (1'000'000, 0xFF'FF)"""
    if not is_word(text, i - 1) or not is_word(text, i + 1):
        return False
    start = i - 1
    while start > 0 and (is_word(text, start - 1) or text[start - 1] in "'."):
        start -= 1
    return text[start].isdigit() or (text[start] == "." and text[start + 1].isdigit())


def literal_end(text, i):
    """the index past the string, raw string or char literal that opens at text[i], or None
    if none does"""
    c = text[i]
    if c in "uULR" and not is_word(text, i - 1):
        raw = RAW_STRING.match(text, i)
        if raw:
            close = text.find(")" + raw.group(1) + '"', raw.end())
            return len(text) if close < 0 else close + len(raw.group(1)) + 2
    if c != '"' and (c != "'" or digit_separator(text, i)):
        return None
    j, n = i + 1, len(text)
    while j < n:
        if text[j] == "\\":
            j += 2
        elif text[j] == c:
            return j + 1
        elif text[j] == "\n":    # an unterminated literal ends at its line
            return j
        else:
            j += 1
    return n


def resolve_conditionals(lines, directives):
    """blanks the branches of #if groups that a compiler would not see together (see
    blank_cpp); directives: (line index, kind, condition)"""
    def group(k):
        """the branches [first line, end line, inactive, nested groups, directive] of the
        group that opens at directives[k], and the index past its #endif"""
        branches = [[directives[k][0], None, directives[k][2] == "0", [], "if"]]
        k += 1
        while k < len(directives):
            line, kind, condition = directives[k]
            if kind in ("if", "ifdef", "ifndef"):
                nested, k = group(k)
                branches[-1][3].append(nested)
                continue
            branches[-1][1] = line
            if kind == "endif":
                return branches, k + 1
            branches.append([line, None, kind == "elif" and condition == "0", [], kind])
            k += 1
        branches[-1][1] = len(lines)
        return branches, k

    k = 0
    while k < len(directives):
        if directives[k][1] in ("if", "ifdef", "ifndef"):
            branches, k = group(k)
            keep_branches(lines, branches)
        else:
            k += 1


def keep_branches(lines, branches):
    """resolves a group's nested groups, then keeps of its active (not #if 0) branches: all if
    each leaves the braces balanced, else the first balanced one (without #else, the empty
    branch that the missing #else stands for: none), else the first; blanks the others"""
    for _, _, _, nested, _ in branches:
        for inner in nested:
            keep_branches(lines, inner)
    balances = [sum(lines[m].count("{") - lines[m].count("}") for m in range(first, end))
                for first, end, _, _, _ in branches]
    active = [k for k, branch in enumerate(branches) if not branch[2]]
    if all(balances[k] == 0 for k in active):
        kept = set(active)
    elif not any(branch[4] == "else" for branch in branches):
        kept = set()
    else:
        kept = {next((k for k in active if balances[k] == 0), active[0])}
    for k, (first, end, _, _, _) in enumerate(branches):
        if k not in kept:
            for m in range(first, end):
                lines[m] = " " * len(lines[m])


# ---------------------------------------------------------------- C++: scopes and functions


TOKEN = re.compile(r"[A-Za-z_]\w*|\d[\w.']*|::|->|\S")
QUALIFIERS = {"const", "volatile", "noexcept", "override", "final", "&", "&&", "try", "mutable",
              "constexpr", "throw", "__attribute__", "alignas", "[", "]"}
ARGUMENT_QUALIFIERS = {"noexcept", "throw", "__attribute__", "alignas"}
MACRO = re.compile(r"^[A-Z_][A-Z0-9_]*$")
CLASS_KEYS = {"class", "struct", "union"}
OPERATOR_CHARS = set("=!<>+-*/%&|^~")


def tokens(code):
    """(text, line) of each token of blanked code"""
    found, line, last = [], 1, 0
    for match in TOKEN.finditer(code):
        line += code.count("\n", last, match.start())
        last = match.start()
        found.append((match.group(), line))
    return found


def matching(toks, i, open_, close):
    """index of the token that closes the group opening at toks[i]"""
    depth = 0
    for j in range(i, len(toks)):
        if toks[j][0] == open_:
            depth += 1
        elif toks[j][0] == close:
            depth -= 1
            if depth == 0:
                return j
    return len(toks) - 1


def strip_template(head):
    """the head without its leading template <...> clauses and [[attributes]]"""
    while head:
        if head[0][0] == "template" and len(head) > 1 and head[1][0] == "<":
            depth, paren, j = 0, 0, 1
            for j in range(1, len(head)):
                t = head[j][0]
                paren += (t == "(") - (t == ")")
                if paren == 0:
                    depth += (t == "<") - (t == ">")
                    if depth == 0:
                        break
            head = head[j + 1:]
        elif head[0][0] == "[" and len(head) > 1 and head[1][0] == "[":
            head = head[matching(head, 0, "[", "]") + 1:]
        else:
            return head
    return head


def paren_groups(head):
    """(open, close) indices of the parenthesised groups at depth 0 of a head"""
    groups, i = [], 0
    while i < len(head):
        if head[i][0] == "(":
            close = matching(head, i, "(", ")")
            groups.append((i, close))
            i = close + 1
        else:
            i += 1
    return groups


def signature_rest_ok(rest):
    """whether the tokens between a parameter list and a body are those of a signature:
    qualifiers, noexcept(...), attributes, a trailing return type, a ctor-initializer list,
    or macros in capitals; returns "init" for an initializer list, True, or False"""
    i = 0
    while i < len(rest):
        t = rest[i][0]
        if t == ":":
            return "init"
        if t in ("->", "requires"):
            return True
        if t == "(" and i > 0 and (rest[i - 1][0] in ARGUMENT_QUALIFIERS
                                   or MACRO.match(rest[i - 1][0])):
            i = matching(rest, i, "(", ")") + 1
            continue
        if t in QUALIFIERS or MACRO.match(t):
            i += 1
            continue
        return False
    return True


def function_name(before):
    """the (qualified) name that ends the tokens before a parameter list"""
    words = [t for t, _ in before]
    if "operator" in words:
        k = len(words) - 1 - words[::-1].index("operator")
        name = "operator" + "".join(" " + w if re.match(r"\w", w) else w for w in words[k + 1:])
        k -= 1
    elif words and re.match(r"[A-Za-z_~]", words[-1]):
        name, k = words[-1], len(words) - 2
        if k >= 0 and words[k] == "~":
            name, k = "~" + name, k - 1
    else:
        return "".join(words[-3:]) or "?"
    while k >= 1 and words[k] == "::":
        k -= 1
        if words[k] == ">":    # a template-id: A<T>::f
            depth = 0
            while k >= 0:
                depth += (words[k] == ">") - (words[k] == "<")
                k -= 1
                if depth == 0:
                    break
        if k >= 0:
            name, k = words[k] + "::" + name, k - 1
    return name


def classify(head):
    """what a '{' after these head tokens opens at a declarative scope: ("namespace", name),
    ("class", name), ("function", name, first line, in a ctor-initializer list) (a lambda
    bound to a name counts as a function), or ("other",): an enum, an initializer, ..."""
    words = [t for t, _ in head]
    if "namespace" in words[:words.index("(") if "(" in words else len(words)]:
        k = words.index("namespace")
        return ("namespace", "".join(words[k + 1:]))
    if words[:2] == ["extern", '"']:
        return ("namespace", "")
    body = strip_template(head)
    bwords = [t for t, _ in body]
    while bwords and bwords[0] in ("typedef", "export", "inline", "static"):
        bwords, body = bwords[1:], body[1:]
    if not bwords or bwords[0] == "enum":
        return ("other",)
    if bwords[0] in CLASS_KEYS:
        return ("class", class_name(bwords[1:]))
    equals = assignment(bwords)
    if equals is not None:
        if equals + 1 < len(bwords) and bwords[equals + 1] == "[" and equals > 0:
            return ("function", bwords[equals - 1] + " (lambda)", body[0][1], False)
        return ("other",)
    for start, close in paren_groups(body):
        rest = signature_rest_ok(body[close + 1:])
        if rest and start > 0 and bwords[0] not in ("if", "for", "while", "switch", "return"):
            return ("function", function_name(body[:start]), body[0][1], rest == "init")
    return ("other",)


def class_name(words):
    """the (qualified) name after a class key: struct alignas(16) A::B final : C -> A::B"""
    if words[:2] == ["alignas", "("]:
        words = words[words.index(")") + 1:]
    name, k = [], 0
    while k < len(words) and words[k] != "final":
        if words[k] == "<":    # template arguments: A<T>::B -> A::B
            depth = 0
            while k < len(words):
                depth += (words[k] == "<") - (words[k] == ">")
                k += 1
                if depth == 0:
                    break
            continue
        if words[k] != "::" and not re.match(r"[A-Za-z_]\w*$", words[k]):
            break
        name.append(words[k])
        k += 1
    return "".join(name)


def assignment(words):
    """index of a lone '=' at parenthesis depth 0 outside an operator's name, or None"""
    depth, after_operator = 0, False
    for k, w in enumerate(words):
        if w == "operator":
            after_operator = True
        elif w == "(":
            if after_operator:
                after_operator = False
            depth += 1
        elif w == ")":
            depth -= 1
        elif w == "=" and depth == 0 and not after_operator:
            lone = (k == 0 or words[k - 1] not in OPERATOR_CHARS) and \
                (k + 1 == len(words) or words[k + 1] != "=")
            if lone:
                return k
    return None


def cpp_functions(text):
    """(line, name, length) of every function definition at file, namespace or class scope"""
    toks = tokens(blank_cpp(text))
    found, scopes = [], []    # scopes: ("namespace" | "class", name)
    head, i = [], 0
    while i < len(toks):
        t = toks[i][0]
        if t == "}":
            if scopes:
                scopes.pop()
            head, i = [], i + 1
            continue
        if t == ";" or (t == ":" and len(head) == 1 and head[0][0] in ("public", "private",
                                                                      "protected")):
            head, i = [], i + 1
            continue
        if t != "{":
            head.append(toks[i])
            i += 1
            continue
        i = open_brace(toks, i, head, scopes, found)
        if i < 0:    # a member's brace initializer or an expression: part of the head
            i = -i
            continue
        head = []
    return sorted(found)


def open_brace(toks, i, head, scopes, found):
    """handles the '{' at toks[i] after `head`: returns the index to go on from, or minus
    that index when the braces belong to the head (which then holds a placeholder)"""
    depth = sum((t == "(") - (t == ")") for t, _ in head)
    kind = classify(head) if depth == 0 else ("other",)
    in_init = kind[0] == "function" and kind[3]
    if depth > 0 or (in_init and head[-1][0] not in (")", "}")):
        close = matching(toks, i, "{", "}")
        head += [("{", toks[i][1]), ("}", toks[close][1])]
        return -(close + 1)
    if kind[0] in ("namespace", "class"):
        scopes.append(kind)
        return i + 1
    close = matching(toks, i, "{", "}")
    while kind[0] == "function" and close + 2 < len(toks) and toks[close + 1][0] == "catch":
        # the handlers of a function-try-block: catch (...) { ... }
        close = matching(toks, matching(toks, close + 2, "(", ")") + 1, "{", "}")
    if kind[0] == "function":
        prefix = "::".join(s[1] for s in scopes if s[0] == "class" and s[1])
        name = f"{prefix}::{kind[1]}" if prefix else kind[1]
        found.append((kind[2], name, toks[close][1] - kind[2] + 1))
    return close + 1


# ---------------------------------------------------------------- the check


def check(root):
    """(violations, functions): violation lines, and (length, path, line, name) of every
    function found"""
    violations, functions = [], []
    for rel, kind in sources(root):
        with open(os.path.join(root, rel), errors="replace") as f:
            text = f.read()
        lines = count_lines(text)
        if lines > MAX_FILE_LINES:
            violations.append(f"{rel}: {lines} lines (limit {MAX_FILE_LINES})")
        try:
            found = python_functions(text, rel) if kind == "py" else \
                cpp_functions(text) if kind == "cpp" else []
        except SyntaxError as error:
            violations.append(f"{rel}:{error.lineno}: cannot be parsed ({error.msg})")
            continue
        for line, name, length in found:
            functions.append((length, rel, line, name))
            if length > MAX_FUNCTION_LINES:
                violations.append(f"{rel}:{line}: function {name} has {length} lines "
                                  f"(limit {MAX_FUNCTION_LINES})")
    return violations, functions


def main():
    args = sys.argv[1:]
    if not args or args[0].startswith("-"):
        sys.exit(__doc__)
    root = os.path.abspath(args[0])
    longest = int(args[args.index("--longest") + 1]) if "--longest" in args else 0
    violations, functions = check(root)
    if longest:
        print(f"the {longest} longest functions:")
        for length, rel, line, name in sorted(functions, key=lambda f: -f[0])[:longest]:
            print(f"  {length:4d}  {rel}:{line}  {name}")
    for violation in violations:
        print(violation)
    print(f"{len(violations)} violation(s) of the code-shape rules ({MAX_FILE_LINES} lines a "
          f"file, {MAX_FUNCTION_LINES} a function) in src/, tools/, bench/; "
          f"{len(functions)} functions checked")
    sys.exit(1 if violations else 0)


if __name__ == "__main__":
    main()
