"""The cases of the malformed-input corpus, family by family (see corpus.py for
the marker notation: «» is where an error is expected)."""
from corpus import Case

BOT = "ROBOT bot {\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n"

# A complete, runnable model: fixed base, one revolute link, 10 ms experiment.
# {body}, {link}, {robot}, {experiment}, {top} are spliced in by physical cases.
RUNNABLE = """{top}ROBOT bot {{
  base = fixed;{robot}
  BODY trunk {{ {trunk}{body} }}
  CHAIN arm {{
    LINK rod {{ {rod}{link} }}
  }}
}}
{env}EXPERIMENT e {{ {timing}{experiment} }}
"""
TRUNK = "mass = 1 kg; box = (10 cm, 10 cm, 2 cm);"
ROD = "dh = (0, 0, 0, 0); mass = 0.1 kg; length = 10 cm;"
TIMING = "duration = 10 ms; timestep = 1 ms;"
# A SimplePD controller wired to the runnable model's joint.
PD = ("CONTROLLER c {{ class = \"SimplePD\"; kp = {kp};{ctrl}\n"
      "  INPUTVAR angle {{ feature = bot.arm.rod.Joint_Angle;{inp} }}\n"
      "  INPUTVAR goal {{ feature = bot.arm.rod.Joint_GoalAngle; }}\n"
      "  OUTPUTVAR torque {{ feature = bot.arm.rod.Joint_Torque; }}\n}}\n")


def pd(kp="1", ctrl="", inp=""):
    return PD.format(kp=kp, ctrl=ctrl, inp=inp)


def runnable(top="", robot="", body="", link="", experiment="", trunk=TRUNK, rod=ROD, env="", timing=TIMING):
    return RUNNABLE.format(top=top, robot=robot, body=body, link=link, experiment=experiment, trunk=trunk, rod=rod,
                           env=env, timing=timing)


def lexical():
    f = "lexical"
    out = []
    for name, ch in [("at", "@"), ("hash", "#"), ("dollar", "$"), ("backtick", "`"), ("question", "?"),
                     ("backslash", "\\"), ("tilde", "~"), ("percent", "%"), ("ampersand", "&"), ("pipe", "|"),
                     ("exclamation", "!"), ("single_quote", "'")]:
        out.append(Case(f, f"char_{name}", f"the character {ch!r} is not part of the language",
                        f"ROBOT bot {{\n  BODY base {{ mass = 1 kg «»{ch} 2; }}\n}}\n", [("", "invalid character")]))
    for name, byte in [("soh", "\x01"), ("bel", "\x07"), ("esc", "\x1b"), ("del", "\x7f"), ("vertical_tab", "\x0b")]:
        out.append(Case(f, f"control_{name}", f"control byte {byte!r} inside a body",
                        f"ROBOT bot {{\n  BODY base {{ mass = «»{byte}1 kg; }}\n}}\n", [("", "invalid")]))
    out.append(Case(f, "nul_byte", "a NUL byte between two properties",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; «»\x00 }\n}\n", [("", "NUL byte in file")]))
    out.append(Case(f, "nul_bytes_only_line", "a line of NUL bytes",
                    "ROBOT bot {\n«»\x00\x00\x00\x00\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n", [("", "NUL byte in file")]))
    for name, raw in [("lone_ff", "\udcff"), ("truncated_2byte", "\udcc3"), ("overlong_slash", "\udcc0\udcaf"),
                      ("surrogate", "\udced\udca0\udc80"), ("continuation_only", "\udc80\udc80")]:
        out.append(Case(f, f"utf8_{name}", "a byte sequence that is not UTF-8 in a body",
                        f"ROBOT bot {{\n  BODY base {{ «»{raw} mass = 1 kg; }}\n}}\n", [("", "invalid")]))
    out.append(Case(f, "utf8_invalid_in_comment", "invalid UTF-8 inside a comment",
                    "// caf«»\udce9\nROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); } }\n",
                    [("", "invalid byte 0xe9 (chitin files are UTF-8 text)")]))
    out.append(Case(f, "formfeed", "a form feed between two blocks",
                    BOT + "\x0c\n" + BOT.replace("bot", "bot2"), accepted="a form feed is whitespace, as in C"))
    out.append(Case(f, "utf8_in_comment", "UTF-8 text in comments",
                    "// Ünïcödé ✓ 脚\n/* ½ π */\nROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); } }\n",
                    accepted="UTF-8 is allowed in comments"))
    out.append(Case(f, "utf8_in_string", "UTF-8 in a string value",
                    "EXPERIMENT e { duration = 1 s; LOG l { file = \"données_π.csv\"; record = e.Experiment_Time; } }\n",
                    accepted="strings may hold any UTF-8 text (here a LOG file name)"))
    out.append(Case(f, "utf8_identifier", "a non-ASCII letter in a name",
                    "ROBOT bot {\n  BODY b«»äse { mass = 1 kg; }\n}\n", [("", "invalid character 'ä' (U+00E4)")]))
    out.append(Case(f, "bom_start", "a UTF-8 byte order mark opening the file",
                    "\ufeffROBOT bot {\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n", trailer=True,
                    accepted="a leading UTF-8 byte order mark is skipped, as editors on Windows write one"))
    out.append(Case(f, "bom_middle", "a byte order mark in the middle of a file",
                    "ROBOT bot {\n  \ufeffBODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n",
                    accepted="U+FEFF (zero-width no-break space) is whitespace anywhere, by the grammar's WS rule"))
    out.append(Case(f, "crlf", "Windows line endings throughout",
                    "ROBOT bot {\r\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\r\n}\r\n",
                    accepted="CRLF line endings are whitespace"))
    out.append(Case(f, "crlf_error_position", "an error after CRLF lines keeps its line and column",
                    "ROBOT bot {\r\n  BODY base {\r\n    mass = 1 kg;\r\n    «»masss = 2 kg;\r\n  }\r\n}\r\n",
                    [("", "unknown property 'masss'")]))
    out.append(Case(f, "cr_only", "old Mac line endings (CR only)",
                    "ROBOT bot {\r  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\r}\r",
                    accepted="a lone CR is whitespace"))
    out.append(Case(f, "tabs", "tabs for indentation",
                    "ROBOT bot {\n\tBODY «1»base {\t«2»mas = 1 kg; }\n}\n",
                    [("1", "missing required property 'mass'"), ("2", "unknown property 'mas'")]))
    out.append(Case(f, "unterminated_string", "a string without its closing quote",
                    "CONTROLLER c {\n  class = «»\"SimplePD;\n  kp = 1;\n}\n", [("", "unterminated string")]))
    out.append(Case(f, "unterminated_string_eof", "a string running to the end of the file",
                    "CONTROLLER c { class = «»\"SimplePD", [("", "unterminated string")]))
    out.append(Case(f, "unterminated_comment_eof", "a block comment never closed",
                    "ROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); } }\n«»/* starts here\nand never ends\n",
                    [("", "unterminated comment")]))
    out.append(Case(f, "nested_block_comment", "block comments do not nest: the inner */ ends it",
                    "/* outer /* inner */ «»*/\nROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); } }\n", [("", "unexpected '*'")]))
    out.append(Case(f, "comment_close_only", "a stray */",
                    "ROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); } }\n«»*/\n", [("", "unexpected '*'")]))
    out.append(Case(f, "huge_exponent", "1e400 does not fit a double",
                    "ROBOT bot {\n  BODY base { mass = «»1e400 kg; }\n}\n", [("", "1e400")]))
    out.append(Case(f, "huge_negative_exponent", "-1e400",
                    "ROBOT bot {\n  BODY base { mass = -«»1e400 kg; }\n}\n", [("", "1e400")]))
    out.append(Case(f, "tiny_exponent", "1e-400 underflows to zero",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; com = («»1e-400, 0, 0); }\n}\n", [("", "1e-400")]))
    out.append(Case(f, "many_digits", "a 40-digit integer",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; com = (1234567890123456789012345678901234567890 m, 0, 0); box = (10 cm, 10 cm, 2 cm); }\n}\n",
                    accepted="a long integer is read as the nearest double (1.23e39 m), which is finite"))
    out.append(Case(f, "hex_number", "hexadecimal is not a number form of the language",
                    "ROBOT bot {\n  BODY base { mass = 0x10 «»kg; }\n}\n", [("", "unexpected name 'kg'; expected ';'")]))
    out.append(Case(f, "many_dots", "1.2.3",
                    "ROBOT bot {\n  BODY base { mass = 1.2«».3 kg; }\n}\n", [("", "expected ';' after property 'mass'")]))
    out.append(Case(f, "exponent_without_digits", "1e with nothing after it",
                    "ROBOT bot {\n  BODY base { mass = 1e «»kg; }\n}\n", [("", "unexpected name 'kg'")]))
    out.append(Case(f, "exponent_sign_only", "1e+ with nothing after the sign",
                    "ROBOT bot {\n  BODY base { mass = 1«»e+ kg; }\n}\n", [("", "unknown unit 'e'")]))
    out.append(Case(f, "digit_separator", "1_000 is not a number",
                    "ROBOT bot {\n  BODY base { mass = 1_000 «»g; }\n}\n", [("", "unexpected name 'g'")]))
    out.append(Case(f, "leading_dot", "a number written .5",
                    "ROBOT bot {\n  BODY base { mass = .5 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n",
                    accepted="'.5' is a number (0.5), as in C"))
    out.append(Case(f, "unit_glued", "a unit written without a space: 5kg",
                    "ROBOT bot {\n  BODY base { mass = 5kg; box = (10 cm, 10 cm, 2 cm); }\n}\n",
                    accepted="a unit may follow its number without a space"))
    out.append(Case(f, "long_name", "a body name 20,000 letters long",
                    "ROBOT bot {\n  BODY " + "b" * 20000 + " { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n",
                    accepted="names have no length limit (only the file size has one)"))
    out.append(Case(f, "only_comments", "a file holding nothing but comments",
                    "// nothing here\n/* nor here */\n", accepted="an empty description is a valid (empty) file"))
    out.append(Case(f, "no_final_newline", "the last line has no newline",
                    "ROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); } }", trailer=False,
                    accepted="a missing final newline does not matter"))
    return out


def syntax():
    f = "syntax"
    out = []
    out.append(Case(f, "missing_semicolon", "a property without its ';'",
                    "ROBOT bot {\n  BODY base { mass = 1 kg«» box = (1, 1, 1); }\n}\n", [("", "expected ';'")]))
    out.append(Case(f, "missing_semicolon_last", "the last property of a block without ';'",
                    "ROBOT bot {\n  BODY base { mass = 1 kg«» }\n}\n", [("", "expected ';'")]))
    out.append(Case(f, "missing_open_brace", "a block without its '{'",
                    "ROBOT bot\n  «»BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n", [("", "expected '{'")],
                    known="the missing '{' is reported as an unexpected '}' at the end of the file, not where the '{' was expected"))
    out.append(Case(f, "missing_close_brace", "a block never closed",
                    "ROBOT bot «»{\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n", [("", "unbalanced braces")]))
    out.append(Case(f, "extra_close_brace", "one '}' too many",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n«»}\n", [("", "unexpected '}'")]))
    out.append(Case(f, "missing_equals", "a property without '='",
                    "ROBOT bot {\n  BODY base { mass«» 1 kg; }\n}\n", [("", "expected '='")]))
    out.append(Case(f, "missing_value", "'mass = ;'",
                    "ROBOT bot {\n  BODY base { mass = «»; }\n}\n", [("", "unexpected ';'; expected a value")]))
    out.append(Case(f, "double_equals", "'mass == 1 kg'",
                    "ROBOT bot {\n  BODY base { mass = «»= 1 kg; }\n}\n", [("", "unexpected '='; expected a value")]))
    out.append(Case(f, "missing_comma", "a tuple without commas",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; box = (1 m «»2 m 3 m); }\n}\n",
                    [("", "unexpected number '2'; expected ')' or ','")],
                    known="error recovery reports two more errors (';' expected at 'm 3 m', then at ')') for the one missing comma"))
    out.append(Case(f, "trailing_comma", "a tuple ending with ','",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; box = (1 m, 2 m, «»); }\n}\n", [("", "unexpected ')'; expected a value")]))
    out.append(Case(f, "empty_tuple", "'()'",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; box = «»(); }\n}\n", [("", "'box' expects a 3-vector")]))
    out.append(Case(f, "unclosed_paren", "a tuple never closed",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; box = (1 m, 2 m, 3 m«»; }\n}\n", [("", "expected ')' or ','")]))
    out.append(Case(f, "extra_paren", "one ')' too many",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; box = (1 m, 2 m, 3 m)«»); }\n}\n", [("", "unexpected ')'; expected ';'")]))
    out.append(Case(f, "block_without_name", "'ROBOT {'",
                    "ROBOT «1»{\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n", [("1", "expected a name for the 'ROBOT' block")],
                    known="after the missing name, the block's closing '}' is also reported as unexpected"))
    out.append(Case(f, "block_two_names", "'ROBOT bot bot2 {'",
                    "ROBOT bot «»bot2 {\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n", [("", "unexpected name 'bot2' after 'ROBOT bot'")]))
    out.append(Case(f, "keyword_as_block_name", "a block named after a kind",
                    "ROBOT bot {\n  BODY BODY { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n",
                    accepted="kinds are not reserved words: a body may be called BODY"))
    out.append(Case(f, "include_as_name", "a body called include",
                    "ROBOT bot {\n  BODY «»include { mass = 1 kg; }\n}\n", [("", "unexpected 'include'")],
                    known="'include' is a keyword everywhere: the body name is reported, then its '{' and the robot's '}' cascade"))
    out.append(Case(f, "const_as_const_name", "'const const = 1;'",
                    "const «1»const«2» = 1;\n" + BOT, [("1", "unexpected 'const'; expected a name"), ("2", "expected a name after 'const'")]))
    out.append(Case(f, "stray_semicolons", "';;' at the top level and in a body",
                    "ROBOT bot {\n  BODY base { mass = 1 kg;; box = (10 cm, 10 cm, 2 cm); }\n}\n;\n", accepted="an empty statement ';' is allowed, as in C"))
    out.append(Case(f, "stray_number_top", "a number alone at the top level",
                    "42«»\n" + BOT, [("", "expected ';' after value")],
                    known="'42 ROBOT' reads as a number with the unit 'ROBOT'; the robot's closing '}' is then reported too"))
    out.append(Case(f, "stray_string_top", "a string alone at the top level",
                    "«»\"hello\";\n" + BOT, [("", "an entry must be inside a PANEL")]))
    out.append(Case(f, "property_without_name", "'= 1;'",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; «»= 2; }\n}\n", [("", "unexpected '='; expected a statement or '}'")]))
    out.append(Case(f, "brace_in_tuple", "a '{' inside a tuple",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; box = (1 m, «»{ 2 m }, 3 m); }\n}\n", [("", "unexpected '{'; expected a value")],
                    known="error recovery reports four more errors after the '{' (at '}', ',', ')' and the robot's '}')"))
    out.append(Case(f, "empty_robot", "an empty ROBOT block",
                    "ROBOT «»bot { }\n", [("", "ROBOT 'bot' has no BODY: give it a base body")]))
    out.append(Case(f, "empty_body_block", "an empty BODY block",
                    "ROBOT bot {\n  BODY «»base { }\n}\n", [("", "missing required property 'mass'")]))
    depth = 250
    out.append(Case(f, "deep_blocks", f"{depth} nested LINK blocks (limit 200)",
                    "ROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); } CHAIN c {\n" +
                    "".join("LINK l%d { dh = (0, 0, 0, 0); mass = 1 g;\n" % i for i in range(198)) +
                    "LINK deep «»{ dh = (0, 0, 0, 0); mass = 1 g;\n" +
                    "".join("LINK x%d { dh = (0, 0, 0, 0); mass = 1 g;\n" % i for i in range(depth - 199)) +
                    "}" * (depth + 2) + "\n", [("", "nesting deeper than")]))
    out.append(Case(f, "deep_parens", "500 nested parentheses",
                    "const X = " + "(" * 200 + "«»(" + "(" * 299 + "1" + ")" * 500 + ";\n",
                    [("", "nesting deeper than")]))
    out.append(Case(f, "deep_prefix_minus", "500 prefix minus signs",
                    "const X = " + "-" * 200 + "«»-" + "-" * 299 + "1;\n", [("", "nesting deeper than")]))
    out.append(Case(f, "long_sum", "a sum of 5000 terms (limit 1000 operators)",
                    "const X = «»1" + " + 1" * 5000 + ";\n", [("", "more than")]))
    out.append(Case(f, "long_sum_at_limit", "a sum of 1000 operators",
                    "const X = 1" + " + 1" * 1000 + ";\n" + BOT,
                    accepted="1000 chained operators is the limit (parse_limits::kMaxExpressionDepth), still accepted"))
    out.append(Case(f, "long_sum_over_limit", "a sum of 1001 operators",
                    "const X = «»1" + " + 1" * 1001 + ";\n" + BOT, [("", "more than 1000 levels of operators")]))
    out.append(Case(f, "many_errors", "20 syntax errors in one file (parsing stops after 5)",
                    "".join("ROBOT r%d { mass" % i + ("«%d»" % i if i < 5 else "") + " 1; }\n" for i in range(20)),
                    [(str(i), "expected '=' after 'mass'") for i in range(5)]))
    out.append(Case(f, "many_blocks", "2,000 sibling chains",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n" +
                    "".join(f"  CHAIN c{i} {{ LINK l {{ dh = (0, 0, 0, 0); mass = 1 g; length = 1 cm; }} }}\n" for i in range(2000)) + "}\n",
                    accepted="many blocks are fine (nesting, not breadth, is limited)"))
    out.append(Case(f, "block_in_value", "a block where a value should be",
                    "ROBOT bot {\n  BODY base { mass = BODY «»x { }; }\n}\n", [("", "expected ';' after property 'mass'")],
                    known="'BODY x' reads as a value with a unit; the robot's closing '}' is then reported as unexpected too"))
    out.append(Case(f, "unclosed_rpy", "'rpy(0, 0' without ')'",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; orientation = rpy(0, 0«»; }\n}\n", [("", "expected ')' or ','")]))
    return out


def units():
    f = "units"
    out = []
    for unit in ["kgg", "furlong", "Kg", "sec", "meter", "KG", "mps", "lbs"]:
        out.append(Case(f, f"unknown_{unit}", f"the unknown unit '{unit}'",
                        f"ROBOT bot {{\n  BODY base {{ mass = 1 «»{unit}; }}\n}}\n", [("", f"unknown unit '{unit}'")]))
    for name, prop, value, expect in [
            ("mass_in_metres", "mass", "1 m", "mass"), ("mass_in_degrees", "mass", "1 deg", "mass"),
            ("mass_in_seconds", "mass", "2 s", "mass")]:
        out.append(Case(f, name, f"{prop} = {value}",
                        f"ROBOT bot {{\n  BODY base {{ {prop} = «»{value}; }}\n}}\n", [("", expect)]))
    ctrl = "CONTROLLER c {{ class = \"PD\"; kp = 1;\n  INPUTVAR i {{ feature = c.kp; {p} = «»{v}; }}\n}}\n"
    for name, p, v in [("delay_in_cm", "delay", "3 cm"), ("delay_in_hz", "delay", "5 Hz"),
                       ("samplerate_in_kg", "samplerate", "1 kg"), ("lowpass_in_m", "lowpass", "2 m")]:
        out.append(Case(f, name, f"{p} = {v}", ctrl.format(p=p, v=v), [("", p)]))
    out.append(Case(f, "gravity_as_speed", "gravity in m/s instead of m/s^2",
                    "ENVIRONMENT w { gravity = (0, 0, «»-9.81 m/s); }\n", [("", "gravity")]))
    out.append(Case(f, "timestep_in_hz", "a timestep given as a frequency",
                    "EXPERIMENT e { duration = 1 s; timestep = «»1 kHz; }\n", [("", "timestep")]))
    out.append(Case(f, "mixed_tuple_units", "a box with a mass among its extents",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; box = (1 m, «»2 kg, 3 m); }\n}\n", [("", "element 2 of 'box' expects a length (m), got a mass (kg)")]))
    out.append(Case(f, "unit_on_tuple", "a unit after the closing parenthesis of a tuple",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; box = (1, 2, 3) «»m; }\n}\n", [("", "unexpected name 'm'; expected ';'")]))
    for name, unit in [("dangling_slash", "m/s/"), ("dangling_slash_short", "m/"), ("dangling_star", "N*"),
                       ("dangling_caret", "m^")]:
        out.append(Case(f, name, f"the unit '{unit}' ends with an operator",
                        f"ENVIRONMENT w {{ gravity = (0, 0, -9.81 {unit}«»); }}\n", [("", "unexpected ')'; expected a value")]))
    out.append(Case(f, "power_name", "a unit raised to a name",
                    "ENVIRONMENT w { gravity = (0, 0, -9.81 m/s^«»x); }\n", [("", "unknown name 'x'")]))
    out.append(Case(f, "power_fraction", "a fractional unit power",
                    "ENVIRONMENT w { gravity = (0, 0, -9.81 m/s^«»2.5); }\n", [("", "can only be raised to a whole-number power")]))
    out.append(Case(f, "power_negative", "m*s^-2 for an acceleration",
                    "ENVIRONMENT w { gravity = (0, 0, -9.81 m*s^-2); }\n",
                    accepted="a negative integer unit power is allowed: m*s^-2 is m/s^2"))
    out.append(Case(f, "power_huge", "a unit power of 1000",
                    "ENVIRONMENT w { gravity = (0, 0, -9.81 m^«»1000); }\n", [("", "must lie between -127 and 127, not 1000")]))
    out.append(Case(f, "deg_and_rad", "limits mixing degrees and radians",
                    "ROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n  CHAIN c { LINK l { dh = (0, 0, 0, 0); mass = 1 g; length = 5 cm; limits = (-60 deg, 1 rad); } }\n}\n",
                    accepted="deg and rad are both angles; they convert"))
    out.append(Case(f, "angle_in_metres", "a revolute joint's initial angle in metres",
                    "ROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n  CHAIN c { LINK l { dh = (0, 0, 0, 0); mass = 1 g; initial = «»5 cm; } }\n}\n",
                    [("", "initial")]))
    out.append(Case(f, "dh_alpha_in_metres", "dh alpha given in metres",
                    "ROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n  CHAIN c { LINK l { dh = («»3 cm, 0, 0, 0); mass = 1 g; } }\n}\n",
                    [("", "field 'alpha' of 'dh' expects a plain number or an angle (1), got a length (m)")]))
    out.append(Case(f, "unit_on_string", "a unit after a string",
                    "CONTROLLER c { class = \"PD\" «»kg; }\n", [("", "unexpected name 'kg'; expected ';'")]))
    out.append(Case(f, "unit_twice", "'1 kg kg'",
                    "ROBOT bot {\n  BODY base { mass = 1 kg «»kg; }\n}\n", [("", "unexpected name 'kg'; expected ';'")]))
    out.append(Case(f, "adding_length_and_time", "1 m + 1 s",
                    "const X = «»1 m + 1 s;\n" + BOT, [("", "cannot add s to m: the dimensions differ")]))
    out.append(Case(f, "stiffness_wrong_unit", "a stiffness in N (not N/m)",
                    "MATERIAL m { stiffness = «»1e5 N; }\n", [("", "stiffness")]))
    out.append(Case(f, "compound_ok", "damping written N*s/m",
                    "MATERIAL m { damping = 300 N*s/m; stiffness = 2e3 N/mm; }\n",
                    accepted="compound units convert, prefixed ones included (N/mm)"))
    out.append(Case(f, "unknown_kN", "kN is not in the unit table (N and mN are)",
                    "MATERIAL m { stiffness = 2 «»kN/m; }\n", [("", "unknown unit 'kN'")]))
    out.append(Case(f, "hz_for_samplerate", "a samplerate given as a frequency",
                    "CONTROLLER c { class = \"SineGenerator\"; samplerate = 1 kHz; }\n",
                    accepted="a period may be written as a frequency: 1 kHz is 1 ms"))
    return out


def types():
    f = "types"
    out = []
    link = "ROBOT bot {{ BODY base {{ mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }}\n  CHAIN c {{ LINK l {{ {p} }} }}\n}}\n"
    for name, dh, message in [
            ("dh_three", "«»(0, 0, 0)", "'dh' expects a tuple (alpha, a, d, theta), got a 3-tuple"),
            ("dh_five", "«»(0, 0, 0, 0, 0)", "'dh' expects a tuple (alpha, a, d, theta), got a 5-tuple"),
            ("dh_scalar", "«»0", "'dh' expects a tuple (alpha, a, d, theta), got a number"),
            ("dh_named_typo", "(alfa = «»0, a = 0, d = 0, theta = 0)", "unknown field 'alfa' in 'dh'"),
            ("dh_named_twice", "(alpha = 0, alpha = «»0, d = 0, theta = 0)", "field 'alpha' of 'dh' is given twice")]:
        out.append(Case(f, name, "dh = " + dh.replace("«»", ""), link.format(p=f"dh = {dh}; mass = 1 g;"),
                        [("", message)]))
    out.append(Case(f, "dh_positional_after_named", "dh = (alpha = 0, 0, 0, 0): each positional value is wrong",
                    link.format(p="dh = (alpha = 0, «1»0, «2»0, «3»0); mass = 1 g;"),
                    [(str(i), "positional value after named ones in 'dh'") for i in (1, 2, 3)]))
    body = "ROBOT bot {{\n  BODY base {{ mass = 1 kg; {p} }}\n}}\n"
    for name, p, message in [
            ("position_two", "position = «»(1 m, 2 m);", "'position' expects a 3-vector of length (m), got a 2-tuple"),
            ("box_four", "box = «»(1, 2, 3, 4);", "'box' expects a 3-vector of positive length (m), got a 4-tuple"),
            ("position_scalar", "position = «»1 m;", "'position' expects a 3-vector of length (m), got a length (m)"),
            ("cylinder_one", "cylinder = («»1 cm);", "'cylinder' expects a tuple (radius, length), got a length (m)"),
            ("rpy_two", "orientation = «»rpy(0, 0);", "function 'rpy' takes 3 arguments, but 2 were given"),
            ("rpy_four", "orientation = «»rpy(0, 0, 0, 0);", "function 'rpy' takes 3 arguments, but 4 were given"),
            ("sphere_tuple", "sphere = «»(1 cm, 2 cm);", "'sphere' expects a length (m), got a 2-tuple"),
            ("box_string", "box = «»\"big\";", "'box' expects a 3-vector of positive length (m), got a string"),
            ("bool_yes", "fixed = «»yes;", "'fixed' expects true or false, got the name 'yes'"),
            ("bool_one", "fixed = «»1;", "'fixed' expects true or false, got a number"),
            ("bool_string", "fixed = «»\"true\";", "'fixed' expects true or false, got a string"),
            ("bool_upper", "fixed = «»TRUE;", "'fixed' expects true or false, got the name 'TRUE'"),
            ("bool_on", "fixed = «»on;", "'fixed' expects true or false, got the name 'on'")]:
        out.append(Case(f, name, p.replace("«»", ""), body.format(p=p), [("", message)]))
    for name, v in [("bool_true", "true"), ("bool_false", "false")]:
        out.append(Case(f, name, f"fixed = {v}", body.format(p=f"fixed = {v}; box = (10 cm, 10 cm, 2 cm);"),
                        accepted="true and false are the two boolean values"))
    out.append(Case(f, "mass_string", "mass = \"1 kg\"",
                    "ROBOT bot {\n  BODY base { mass = «»\"1 kg\"; }\n}\n", [("", "mass")]))
    out.append(Case(f, "mass_tuple", "mass = (1, 2)",
                    "ROBOT bot {\n  BODY base { mass = «»(1 kg, 2 kg); }\n}\n", [("", "mass")]))
    out.append(Case(f, "class_number", "class = 5",
                    "CONTROLLER c { class = «»5; }\n", [("", "class")]))
    out.append(Case(f, "file_name", "a LOG file given as a bare name",
                    "EXPERIMENT e { duration = 1 s; LOG l { file = «»out; record = e.Experiment_Time; } }\n",
                    [("", "'file' expects a string, got the name 'out'")]))
    exp = "EXPERIMENT e {{ duration = 1 s; integrator = «»{v}; }}\n"
    for name, v, message in [
            ("integrator_rk5", "rk5", "unknown value 'rk5' for 'integrator'"),
            ("integrator_upper", "RK4", "unknown value 'RK4' for 'integrator'"),
            ("integrator_euler2", "euler2", "unknown value 'euler2' for 'integrator'"),
            ("integrator_quoted", "\"rk4\"", "'integrator' expects one of 'euler', 'rk4' or 'dopri5', got a string"),
            ("integrator_number", "1", "'integrator' expects one of 'euler', 'rk4' or 'dopri5', got a number")]:
        out.append(Case(f, name, f"integrator = {v}", exp.format(v=v), [("", message)]))
    for name, v in [("joint_capital", "Revolute"), ("joint_hinge", "hinge")]:
        out.append(Case(f, name, f"joint = {v}", link.format(p=f"dh = (0, 0, 0, 0); mass = 1 g; joint = «»{v};"),
                        [("", f"unknown value '{v}' for 'joint'")]))
    out.append(Case(f, "base_floating", "base = floating",
                    "ROBOT bot {\n  base = «»floating;\n  BODY trunk { mass = 1 kg; }\n}\n",
                    [("", "unknown value 'floating' for 'base'")]))
    out.append(Case(f, "base_property_and_body", "a robot's 'base' property and a body called base",
                    "ROBOT bot {\n  base = fixed;\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n",
                    accepted="children and properties are separate namespaces: a path names the child"))
    out.append(Case(f, "noisemodel_typo", "noisemodel = gausian",
                    "CONTROLLER c { class = \"PD\"; kp = 1; INPUTVAR i { feature = c.kp; noisemodel = «»gausian; } }\n",
                    [("", "gausian")]))
    out.append(Case(f, "log_format_typo", "format = xlsx",
                    "EXPERIMENT e { duration = 1 s; LOG l { file = \"x\"; format = «»xlsx; record = e.Experiment_Time; } }\n",
                    [("", "xlsx")]))
    out.append(Case(f, "material_model_typo", "model = hunt_crossley",
                    "MATERIAL m { model = «»hunt_crossley; }\n", [("", "hunt_crossley")]))
    out.append(Case(f, "controller_param_string", "a controller parameter given as a string (the model compiler checks)",
                    runnable(top="", experiment="") + pd(kp="«»\"high\""), command="run",
                    errors=[("", "controller parameter 'kp' must be a number, got \"high\"")]))
    return out


def schema():
    f = "schema"
    out = []
    for name, kind in [("limb", "LIMB"), ("lowercase", "robot"), ("capitalised", "Robot"), ("joint", "JOINT"),
                       ("plural", "SENSORS")]:
        out.append(Case(f, f"unknown_kind_{name}", f"the unknown block kind {kind}",
                        f"«»{kind} bot {{\n  BODY base {{ mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }}\n}}\n", [("", f"unknown block kind '{kind}'")]))
    for name, src in [
            ("link_top", "«»LINK l { dh = (0, 0, 0, 0); mass = 1 g; }\n"),
            ("ground_in_robot", "ROBOT bot {\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n  «»GROUND g { }\n}\n"),
            ("body_in_experiment", "EXPERIMENT e { duration = 1 s; «»BODY b { mass = 1 kg; } }\n"),
            ("experiment_in_robot", "ROBOT bot {\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n  «»EXPERIMENT e { duration = 1 s; }\n}\n"),
            ("inputvar_in_robot", "ROBOT bot {\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n  «»INPUTVAR i { feature = bot.base.Body_Position; }\n}\n"),
            ("contact_in_chain", "ROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n  CHAIN c { «»CONTACT k { radius = 1 mm; } }\n}\n"),
            ("log_top", "«»LOG l { file = \"x.csv\"; record = bot.base; }\n" + BOT),
            ("robot_in_robot", "ROBOT bot {\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n  «»ROBOT inner { BODY b { mass = 1 kg; } }\n}\n")]:
        out.append(Case(f, f"misplaced_{name}", "a block where its kind may not stand", src, [("", "must be")]))
    for name, src, prop in [
            ("body", "ROBOT bot {\n  BODY base { mass = 1 kg; «»mas = 1 kg; }\n}\n", "mas"),
            ("robot", "ROBOT bot {\n  «»speed = 2;\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n", "speed"),
            ("experiment", "EXPERIMENT e { duration = 1 s; «»steps = 100; }\n", "steps"),
            ("material", "MATERIAL m { «»friction = 0.5; }\n", "friction"),
            ("link", "ROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n  CHAIN c { LINK l { dh = (0, 0, 0, 0); mass = 1 g; «»lenght = 1 cm; } }\n}\n", "lenght"),
            ("ground", "ENVIRONMENT w { GROUND g { «»height = 1 m; } }\n", "height"),
            ("top_level", "«»mass = 1 kg;\n" + BOT, "mass")]:
        out.append(Case(f, f"unknown_property_{name}", f"the unknown property '{prop}'", src, [("", prop)]))
    for name, src, prop in [
            ("mass", "ROBOT bot {\n  BODY «»base { box = (1, 1, 1); }\n}\n", "mass"),
            ("dh", "ROBOT bot { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n  CHAIN c { LINK «»l { mass = 1 g; } }\n}\n", "dh"),
            ("class", "CONTROLLER «»c { kp = 1; }\n", "class"),
            ("duration", "EXPERIMENT «»e { timestep = 1 ms; }\n", "duration"),
            ("log_file", "EXPERIMENT e { duration = 1 s; LOG «»l { record = e.Experiment_Time; } }\n", "file"),
            ("log_record", "EXPERIMENT e { duration = 1 s; LOG «»l { file = \"x.csv\"; } }\n", "record"),
            ("obstacle_box", "ENVIRONMENT w { OBSTACLE «»o { position = (1, 0, 0); } }\n", "box"),
            ("perturb_body", "EXPERIMENT e { duration = 1 s; PERTURB «»p { at = 0.5 s; force = (1, 0, 0); } }\n", "body")]:
        out.append(Case(f, f"missing_{name}", f"required property '{prop}' left out", src,
                        [("", f"missing required property '{prop}'")]))
    out.append(Case(f, "terrain_no_source", "a TERRAIN with neither heightfield nor grid",
                    "ENVIRONMENT w { TERRAIN «»t { size = (1, 1, 0.1); } }\n", [("", "heightfield")]))
    out.append(Case(f, "duplicate_property", "mass given twice",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; «»mass = 2 kg; }\n}\n", [("", "duplicate property 'mass'")]))
    out.append(Case(f, "duplicate_block", "two bodies called base",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n  BODY «»base { mass = 1 kg; }\n}\n",
                    [("", "redefinition of 'base'")]))
    out.append(Case(f, "duplicate_robot", "two robots called bot",
                    BOT + "ROBOT «»bot { BODY b { mass = 1 kg; } }\n", [("", "redefinition of 'bot'")]))
    out.append(Case(f, "same_name_other_scope", "two robots each with a body called base",
                    BOT + "ROBOT bot2 { BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); } }\n",
                    accepted="names only need to be unique among their neighbours"))
    out.append(Case(f, "panel_property", "a property inside a PANEL",
                    BOT + "EXPERIMENT e { duration = 1 s; PANEL p { «»x = 1; } }\n", [("", "unknown property 'x' in PANEL 'p'")]))
    out.append(Case(f, "bare_entry_in_body", "a bare reference in a BODY",
                    "ROBOT bot {\n  BODY base { mass = 1 kg; «»bot.base; }\n}\n", [("", "bare entry")]))
    return out



LEGBOT = ("ROBOT bot {{\n  BODY base {{ mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }}\n"
          "  CHAIN leg {{ LINK femur {{ dh = (0, 0, 0, 0); mass = 20 g; length = 5 cm; CONTACT foot {{ radius = 5 mm; }} }} }}\n"
          "{inner}}}\n{outer}")


def ctrl(inner, cls="PD"):
    return "  CONTROLLER c {\n    class = \"" + cls + "\";\n    " + inner + "\n  }\n"


def references():
    f = "references"
    out = []
    for name, inner, message in [
            ("misspelt_link", "INPUTVAR a { feature = leg.«»femr.Joint_Angle; }", "unknown name 'femr' in CHAIN 'bot.leg'"),
            ("misspelt_feature", "INPUTVAR a { feature = leg.femur.«»Joint_Angel; }", "unknown name 'Joint_Angel'"),
            ("misspelt_robot", "INPUTVAR a { feature = «»bto.leg.femur.Joint_Angle; }", "unknown name 'bto'"),
            ("whole_link", "INPUTVAR a { feature = «»leg.femur; }", "must name a feature or parameter"),
            ("path_into_feature", "INPUTVAR a { feature = leg.femur.Joint_Angle.«»x; }", "'Joint_Angle' of LINK 'bot.leg.femur' is a scalar: it has no component 'x'"),
            ("path_into_property", "INPUTVAR a { feature = base.mass.«»value; }", "'mass' is a property of BODY 'bot.base': nothing can follow it"),
            ("readonly_output", "OUTPUTVAR o { feature = «»leg.femur.Joint_Angle; }", "is read-only"),
            ("wildcard_input", "INPUTVAR a { feature = bot.«»*.femur.Joint_Angle; }", "a wildcard '*' is not allowed in 'feature'"),
            ("feature_number", "INPUTVAR a { feature = «»5; }", "'feature' expects a reference to a feature or parameter, got a number"),
            ("feature_string", "INPUTVAR a { feature = «»\"leg.femur.Joint_Angle\"; }", "'feature' expects a reference to a feature or parameter, got a string"),
            ("contact_feature_on_link", "INPUTVAR a { feature = leg.femur.«»Contact_Force; }", "unknown name 'Contact_Force' in LINK 'bot.leg.femur'")]:
        out.append(Case(f, name, "an INPUTVAR/OUTPUTVAR feature path", LEGBOT.format(inner=ctrl(inner), outer=""),
                        [("", message)]))
    out.append(Case(f, "property_as_parameter", "an INPUTVAR reading a body's mass (a path the front end resolves; the model compiler refuses it: a property is not simulated)",
                    LEGBOT.format(inner=ctrl("INPUTVAR angle { feature = «»base.mass; }\n    INPUTVAR goal { feature = leg.femur.Joint_GoalAngle; }", "SimplePD"), outer=""),
                    [("", "'bot.base.mass' is not simulated: a controller input cannot read it")]))
    out.append(Case(f, "controller_parameter", "an INPUTVAR reading another controller's parameter",
                    LEGBOT.format(inner=ctrl("kp = 2; INPUTVAR angle { feature = c.kp; }\n    INPUTVAR goal { feature = leg.femur.Joint_GoalAngle; }", "SimplePD"), outer=""),
                    accepted="controller parameters are reachable by path"))
    for name, inner, message in [
            ("parent_chain", "  CHAIN arm { parent = «»leg; LINK a { dh = (0, 0, 0, 0); mass = 1 g; } }\n", "must refer to"),
            ("parent_unknown", "  CHAIN arm { parent = «»trunk; LINK a { dh = (0, 0, 0, 0); mass = 1 g; } }\n", "unknown name 'trunk'"),
            ("sensor_link_is_body", "  SENSOR s { class = \"Strain\"; link = «»base; }\n", "'link' must refer to a LINK, but 'base' is a BODY"),
            ("actuator_joint_is_body", "  ACTUATOR a { class = \"Muscle\"; joint = «»base; }\n", "must refer to a LINK"),
            ("material_is_body", "  BODY b2 { mass = 1 kg; material = «»base; }\n", "must refer to a MATERIAL"),
            ("material_not_included", "  BODY b2 { mass = 1 kg; material = «»rubber; }\n", "unknown name 'rubber'")]:
        out.append(Case(f, name, "a reference to the wrong kind of object", LEGBOT.format(inner=inner, outer=""),
                        [("", message)]))
    out.append(Case(f, "chain_parent_own_link", "a chain hanging from one of its own links (a cycle; the model compiler checks)",
                    runnable(robot="\n  CHAIN loop { parent = «»loop.l; LINK l { dh = (0, 0, 0, 0); mass = 1 g; length = 1 cm; } }"),
                    [("", "a cycle of CHAIN parents")], command="run"))
    out.append(Case(f, "chain_parents_cycle", "two chains hanging from each other's links",
                    runnable(robot="\n  CHAIN p { parent = «1»q.b; LINK a { dh = (0, 0, 0, 0); mass = 1 g; length = 1 cm; } }"
                             "\n  CHAIN q { parent = «2»p.a; LINK b { dh = (0, 0, 0, 0); mass = 1 g; length = 1 cm; } }"),
                    [("1", "a cycle of CHAIN parents"), ("2", "a cycle of CHAIN parents")], command="run"))
    out.append(Case(f, "material_self", "a material whose material is itself",
                    "MATERIAL m { «»material = m; }\n", [("", "unknown property 'material'")]))
    for name, log, message in [
            ("log_nothing", "record = bot.*.«»tibia.Joint_Angle;", "'bot.*.tibia.Joint_Angle' matches nothing: nothing at 'bot.*' has a 'tibia'"),
            ("log_unknown", "record = bot.«»base2.Body_Position;", "unknown name 'base2'"),
            ("log_empty_segment", "record = bot.«».base;", "unexpected '.'; expected a name"),
            ("log_trailing_dot", "record = bot.base.«»;", "expected a name after '.'")]:
        out.append(Case(f, name, "a LOG record path", LEGBOT.format(inner="", outer=
                        "EXPERIMENT e { duration = 1 s; LOG l { file = \"x.csv\"; " + log + " } }\n"), [("", message)]))
    out.append(Case(f, "perturb_contact", "a PERTURB pushing a contact",
                    LEGBOT.format(inner="", outer="EXPERIMENT e { duration = 1 s; PERTURB p { at = 0; body = «»bot.leg.femur.foot; } }\n"),
                    [("", "must refer to")]))
    out.append(Case(f, "panel_unknown", "a PANEL entry naming nothing",
                    LEGBOT.format(inner="", outer="EXPERIMENT e { duration = 1 s; PANEL p { bot.«»knee.kp; } }\n"),
                    [("", "unknown name 'knee'")]))
    out.append(Case(f, "tunable_feature", "a tunable naming a state feature, not a parameter",
                    runnable(experiment=" tunable = «»bot.arm.rod.Joint_Angle;"), [("", "tunable")],
                    known="a state feature in `tunable` is accepted by check, run and build (which ignores it); only parameters can be tunable"))
    out.append(Case(f, "other_robot", "a controller reading a joint of another robot",
                    LEGBOT.format(inner="", outer="ROBOT two { BODY b { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n" +
                                  ctrl("INPUTVAR angle { feature = bot.leg.femur.Joint_Angle; }\n    INPUTVAR goal { feature = bot.leg.femur.Joint_GoalAngle; }", "SimplePD") + "}\n"),
                    accepted="absolute paths reach every robot"))
    return out


TEMPLATE_LEG = "TEMPLATE LEG(side, x) { attach = (x, side * 6 cm, 0); LINK a { dh = (0, 0, 0, 0); mass = 10 g; length = 5 cm; } }\n"


def tbot(lines):
    return "ROBOT bot {\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n" + lines + "}\n"


def templates():
    f = "templates"
    out = []
    for name, inst, message in [
            ("missing_argument", "  LEG «»lf(side = 1);\n", "template 'LEG' needs argument 'x'"),
            ("too_many_positional", "  LEG lf(1, 2 cm, «»3);\n", "too many arguments for template 'LEG'"),
            ("unknown_parameter", "  LEG lf(side = 1, x = 0, «»y = 2);\n", "template 'LEG' has no parameter 'y'"),
            ("argument_twice", "  LEG lf(side = 1, x = 0, «»x = 1 cm);\n", "argument 'x' is given twice"),
            ("no_parentheses", "  LEG lf«»;\n", "unexpected ';' after 'LEG lf'"),
            ("unknown_template", "  «»LEGG lf(side = 1, x = 0);\n", "LEGG"),
            ]:
        out.append(Case(f, name, "an instantiation of LEG(side, x)", TEMPLATE_LEG + tbot(inst), [("", message)]))
    out.append(Case(f, "positional_after_named", "a positional argument after a named one (so x is missing too)",
                    TEMPLATE_LEG + tbot("  LEG «1»lf(side = 1, «2»2 cm);\n"),
                    [("2", "a positional argument cannot follow a named argument"), ("1", "template 'LEG' needs argument 'x'")]))
    out.append(Case(f, "no_arguments", "both arguments missing",
                    TEMPLATE_LEG + tbot("  LEG «»lf();\n"),
                    [("", "template 'LEG' needs argument 'side'"), ("", "template 'LEG' needs argument 'x'")]))
    for name, arg, message in [("argument_string", "\"far\"", "element 1 of 'attach' expects a length (m), got a string"),
                               ("argument_wrong_unit", "2 kg", "element 1 of 'attach' expects a length (m), got a mass (kg)")]:
        out.append(Case(f, name, "an argument of the wrong type, reported where it is used in the template",
                        "TEMPLATE LEG(side, x) { attach = («»x, side * 6 cm, 0); LINK a { dh = (0, 0, 0, 0); mass = 10 g; length = 5 cm; } }\n" +
                        tbot(f"  LEG lf(side = 1, x = {arg});\n"), [("", message)]))
    out.append(Case(f, "duplicate_parameter", "TEMPLATE LEG(x, x)",
                    "TEMPLATE LEG(x, «»x) { attach = (x, 0, 0); }\n" + tbot("  LEG lf(1 cm, 2 cm);\n"),
                    [("", "duplicate parameter 'x'")]))
    out.append(Case(f, "redefinition", "a template defined twice",
                    TEMPLATE_LEG + "TEMPLATE «»LEG(x) { attach = (x, 0, 0); }\n" + tbot(""),
                    [("", "redefinition of template 'LEG'")]))
    out.append(Case(f, "mutual_recursion", "two templates instantiating each other: B is not declared yet in A",
                    "TEMPLATE A(n) { «»B b(n = n); }\nTEMPLATE B(n) { A a(n = n); }\n" + tbot("  A first(n = 0);\n"),
                    [("", "template 'B' is used before its declaration")]))
    out.append(Case(f, "named_like_kind", "a template called BODY",
                    "TEMPLATE «»BODY(x) { }\n" + tbot("  BODY b2 { mass = 1 kg; }\n"), [("", "template 'BODY' has the name of a block kind")]))
    out.append(Case(f, "default_used", "a parameter with a default, left out",
                    "TEMPLATE LEG(x = 2 cm) { attach = (x, 0, 0); LINK a { dh = (0, 0, 0, 0); mass = 10 g; length = 5 cm; } }\n" +
                    tbot("  LEG lf();\n  LEG rf(x = -2 cm);\n"), accepted="defaults fill parameters left out"))
    out.append(Case(f, "default_from_parameter", "a default computed from an earlier parameter",
                    "TEMPLATE LEG(x, y = x * 2) { attach = (x, y, 0); LINK a { dh = (0, 0, 0, 0); mass = 10 g; length = 5 cm; } }\n" +
                    tbot("  LEG lf(x = 1 cm);\n"), accepted="a default may use the parameters before it"))
    out.append(Case(f, "default_wrong_unit", "a default whose unit is wrong where it is used",
                    "TEMPLATE LEG(x = 2 kg) { attach = («»x, 0, 0); LINK a { dh = (0, 0, 0, 0); mass = 10 g; length = 5 cm; } }\n" +
                    tbot("  LEG lf();\n"), [("", "element 1 of 'attach' expects a length (m), got a mass (kg)")]))
    out.append(Case(f, "error_in_body", "an unknown property inside a template, instantiated twice (reported once, with a note naming the 2 instantiations)",
                    "TEMPLATE LEG(x) { attach = (x, 0, 0); LINK a { dh = (0, 0, 0, 0); mass = 10 g; «1»lenght = 1 cm; } }\n" +
                    tbot("  LEG lf(x = 1 cm);\n  LEG rf(x = 2 cm);\n"),
                    [("1", "unknown property 'lenght' in LINK 'a'")]))
    out.append(Case(f, "undefined_in_body", "a template body using an undefined name",
                    "TEMPLATE LEG(x) { attach = («»y, 0, 0); }\n" + tbot("  LEG lf(x = 1 cm);\n"),
                    [("", "element 1 of 'attach' expects a length (m), got the name 'y'")]))
    out.append(Case(f, "unused_with_error", "a template never instantiated, with an unknown property inside",
                    "TEMPLATE LEG(x) { LINK a { dh = (0, 0, 0, 0); mass = 10 g; lenght = 1 cm; } }\n" + tbot(""),
                    accepted="a template's body is checked in each instance; an unused template has none"))
    out.append(Case(f, "kind_robot_in_robot", "a ': ROBOT' template instantiated inside a robot",
                    "TEMPLATE R() : ROBOT { BODY b { mass = 1 kg; } }\n" + tbot("  «»R inner();\n"), [("", "must be")]))
    out.append(Case(f, "kind_unknown", "a template of an unknown kind",
                    "TEMPLATE T() : LIMB { }\n" + tbot("  «»T t();\n"), [("", "unknown block kind 'LIMB'")]))
    out.append(Case(f, "kind_body", "a ': BODY' template",
                    "TEMPLATE BOX(m) : BODY { mass = m; box = (1 cm, 1 cm, 1 cm); }\nROBOT bot {\n  BOX base(m = 2 g);\n}\n",
                    accepted="templates may make any kind of block, here the robot's base body"))
    out.append(Case(f, "inside_block", "a TEMPLATE declared and used inside a robot",
                    "ROBOT bot {\n  TEMPLATE T() : BODY { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n  T base();\n}\n",
                    accepted="templates are scoped like consts: a block may declare its own"))
    out.append(Case(f, "out_of_scope", "a template declared in one robot, used in another",
                    tbot("  TEMPLATE T() : BODY { mass = 1 kg; }\n") + "ROBOT two {\n  «»T b();\n}\n",
                    [("", "T")]))
    out.append(Case(f, "zero_parameters", "a template without parameters",
                    "TEMPLATE LEG() { LINK a { dh = (0, 0, 0, 0); mass = 10 g; length = 5 cm; } }\n" + tbot("  LEG lf();\n"),
                    accepted="a template may have no parameters"))
    return out


def includes():
    f = "includes"
    out = []
    out.append(Case(f, "missing", "an include naming no file",
                    "include «»\"no_such_file.chitin\";\n" + BOT, [("", "cannot find include file 'no_such_file.chitin'")]))
    out.append(Case(f, "cycle", "a includes b, b includes a",
                    "include \"inputs/cycle_a.chitin\";\n" + BOT,
                    [("./inputs/cycle_b.chitin:1:9", "include cycle")],
                    inputs={"cycle_a.chitin": "include \"cycle_b.chitin\";\n",
                            "cycle_b.chitin": "include \"cycle_a.chitin\";\n"}))
    out.append(Case(f, "self", "a file including itself",
                    "include «»\"inputs/self.chitin\";\n" + BOT, [("./inputs/self.chitin:1:9", "include cycle")],
                    inputs={"self.chitin": "include \"self.chitin\";\n"}))
    out.append(Case(f, "self_main", "the main file including itself",
                    "include «»\"@SELF@\";\n" + BOT, [("", "include cycle: ")]))
    out.append(Case(f, "directory", "an include naming a directory",
                    "include «»\"inputs\";\n" + BOT, [("", "include file 'inputs' is a folder")]))
    out.append(Case(f, "empty_name", "include \"\"",
                    "include «»\"\";\n" + BOT, [("", "cannot find include file ''")]))
    out.append(Case(f, "absolute_missing", "an absolute path that does not exist",
                    "include «»\"/nonexistent/x.chitin\";\n" + BOT, [("", "cannot find include file")]))
    out.append(Case(f, "syntax_error_inside", "an included file with a syntax error",
                    "include \"inputs/broken.chitin\";\n" + BOT, [("./inputs/broken.chitin:1:32", "unexpected '='; expected ';'")],
                    inputs={"broken.chitin": "MATERIAL m { stiffness = 1 box = 2; }\n"}))
    out.append(Case(f, "twice", "the same file included twice",
                    "include \"inputs/material.chitin\";\ninclude \"inputs/material.chitin\";\n" + BOT,
                    accepted="a file included twice is read once",
                    inputs={"material.chitin": "MATERIAL felt { stiffness = 1e3 N/m; }\n"}))
    out.append(Case(f, "inside_block", "an include inside a robot",
                    "ROBOT bot {\n  include \"inputs/material.chitin\";\n  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n}\n",
                    [("./inputs/material.chitin:1:1", "MATERIAL must be at the top level or inside ENVIRONMENT, not inside ROBOT")]))
    out.append(Case(f, "dev_null", "an include of /dev/null",
                    "include «»\"/dev/null\";\n" + BOT, [("", "include file '/dev/null' is not a regular file")]))
    out.append(Case(f, "dev_zero", "an include of /dev/zero (endless)",
                    "include «»\"/dev/zero\";\n" + BOT, [("", "include file '/dev/zero' is not a regular file")]))
    out.append(Case(f, "empty_file", "an include of an empty file",
                    "include \"inputs/empty.chitin\";\n" + BOT, accepted="an empty file is a valid (empty) description",
                    inputs={"empty.chitin": ""}))
    out.append(Case(f, "binary", "an include of a file holding NUL bytes",
                    "include \"inputs/binary.chitin\";\n" + BOT, [("./inputs/binary.chitin:1:3", "NUL byte in file")],
                    inputs={"binary.chitin": "ab\x00\x01\x02cd\n"}))
    out.append(Case(f, "no_semicolon", "include without ';'",
                    "include \"inputs/material.chitin\"«»\n" + BOT, [("", "expected ';' after include")]))
    out.append(Case(f, "number", "include 5",
                    "include «»5;\n" + BOT, [("", "unexpected number '5'; expected a string")]))
    for name, other, known in [
            ("main_dev_zero", "/dev/zero", None),
            ("main_directory", "inputs", None),
            ("main_dev_null", "/dev/null", None)]:
        out.append(Case(f, name, f"{other} given as a main file next to this one (// args)", BOT, args=other,
                        errors=[("chitin", f"'{other}'")], known=known))
    out.append(Case(f, "stdlib", "the standard library's materials",
                    "include \"materials.chitin\";\nROBOT bot { BODY base { mass = 1 kg; material = rubber; box = (10 cm, 10 cm, 2 cm); } }\n",
                    accepted="materials.chitin is found on the standard library path"))
    return out


def consts():
    f = "consts"
    out = []
    for name, src, message in [
            ("undefined", "const A = «»B * 2;\n", "unknown name 'B'"),
            ("redefinition", "const A = 1;\nconst «»A = 2;\n", "redefinition"),
            ("use_before_definition", "const A = «»B;\nconst B = 1;\n", "'B' is used before its declaration"),
            ("cycle", "const A = «»B;\nconst B = A;\n", "'B' is used before its declaration"),
            ("self_reference", "const A = «»A + 1;\n", "'A' is used before its declaration"),
            ("divide_by_zero", "const A = «»1 / 0;\n", "division by zero"),
            ("divide_length_by_zero", "const A = «»1 m / 0;\n", "division by zero"),
            ("zero_by_zero", "const A = «»0 / 0;\n", "division by zero"),
            ("sqrt_negative", "const A = sqrt(«»-1);\n", "cannot take the square root of a negative number"),
            ("sqrt_length", "const A = sqrt(«»1 m);\n", "cannot take the square root of a quantity in m"),
            ("sqrt_two_arguments", "const A = «»sqrt(1, 2);\n", "takes 1 argument"),
            ("unknown_function", "const A = «»sqr(2);\n", "unknown function 'sqr'"),
            ("inf_name", "const A = inf;\nconst B = «»A * 2;\n", "unknown name 'inf' in arithmetic"),
            ("nan_name", "const A = «»nan + 1;\n", "unknown name 'nan' in arithmetic"),
            ("overflow", "const A = «»1e308 * 10;\n", "the result is not a finite number"),
            ("overflow_power", "const A = «»10 ^ 400;\n", "the result is not a finite number"),
            ("exponent_with_unit", "const A = 2 ^ («»1 m);\n", "an exponent must be dimensionless"),
            ("string_arithmetic", "const S = \"a\";\nconst A = «»S * 2;\n", "a string cannot be used in arithmetic"),
            ("tuple_plus_number", "const A = «»(1, 2) + 1;\n", "cannot add a number to a 2-tuple"),
            ]:
        out.append(Case(f, name, src.strip().replace("«»", "").replace("\n", " "), src + BOT, [("", message)]))
    out.append(Case(f, "string_as_mass", "a string constant used as a mass",
                    "const M = \"heavy\";\nROBOT bot {\n  BODY base { mass = «»M; }\n}\n", [("", "mass")]))
    out.append(Case(f, "tuple_as_mass", "a tuple constant used as a mass",
                    "const M = (1 kg, 2 kg);\nROBOT bot {\n  BODY base { mass = «»M; }\n}\n", [("", "mass")]))
    out.append(Case(f, "huge_product", "a product of 900 factors of 1.0001",
                    "const A = 1" + " * 1.0001" * 900 + ";\n" + BOT, accepted="long expressions under the limit evaluate"))
    out.append(Case(f, "named_like_unit", "a constant called m",
                    "const m = 2;\nROBOT bot {\n  BODY base { mass = 1 kg; box = (1 m, 1 m, 1 m); com = (m, 0, 0); }\n}\n",
                    accepted="units and constants live apart: `1 m` is a metre, a bare `m` the constant (2)"))
    out.append(Case(f, "const_in_block", "a const declared inside a robot",
                    "ROBOT r { const K = 1 kg; BODY b { mass = K; box = (10 cm, 10 cm, 2 cm); } }\n", accepted="consts are scoped to their block"))
    out.append(Case(f, "const_out_of_scope", "a block's const used outside it",
                    "ROBOT r { const K = 1 kg; BODY b { mass = K; } }\nROBOT s { BODY b { mass = «»K; } }\n", [("", "K")]))
    out.append(Case(f, "used_in_unit_position", "a constant written where a unit goes",
                    "const K = 2;\nROBOT bot {\n  BODY base { mass = 1 «»K; }\n}\n", [("", "unknown unit 'K'")]))
    return out



def physical():
    f = "physical"
    out = []
    # (name, what, part of RUNNABLE: text; «» marks the error), expected message
    for name, what, part, text, message in [
            ("sphere_negative", "a sphere of negative radius", "trunk", "mass = 1 kg; sphere = «»-1 cm;", "sphere"),
            ("body_mass_negative", "a body of negative mass", "trunk", "mass = «»-1 kg; box = (10 cm, 10 cm, 2 cm);", "the mass of BODY 'bot.trunk' must be positive, got -1 kg"),
            ("body_mass_zero", "a body of zero mass", "trunk", "mass = «»0 kg; box = (10 cm, 10 cm, 2 cm);", "the mass of BODY 'bot.trunk' must be positive, got 0 kg"),
            ("link_mass_negative", "a link of negative mass", "rod", "dh = (0, 0, 0, 0); mass = «»-0.1 kg; length = 10 cm;", "the mass of LINK 'bot.arm.rod' must be positive, got -0.1 kg"),
            ("link_mass_zero", "a link of zero mass", "rod", "dh = (0, 0, 0, 0); mass = «»0 kg; length = 10 cm;", "the mass of LINK 'bot.arm.rod' must be positive, got 0 kg"),
            ("inertia_zero", "a body with zero inertia", "trunk", "mass = 1 kg; inertia = «»(0, 0, 0, 0, 0, 0);", "inertia"),
            ("inertia_negative", "a negative moment of inertia", "trunk", "mass = 1 kg; inertia = «»(-1, 1, 1, 0, 0, 0);", "inertia"),
            ("inertia_triangle", "moments violating the triangle inequality", "trunk", "mass = 1 kg; inertia = «»(1, 1, 3, 0, 0, 0);", "inertia"),
            ("box_negative", "a box with a negative extent", "trunk", "mass = 1 kg; box = («»-10 cm, 10 cm, 2 cm);", "element 1 of 'box' must be positive"),
            ("cylinder_negative", "a cylinder of negative radius", "trunk", "mass = 1 kg; cylinder = «»(-1 cm, 2 cm);", "cylinder"),
            ("length_negative", "a link of negative length", "rod", "dh = (0, 0, 0, 0); mass = 0.1 kg; length = «»-10 cm;", "length"),
            ("limits_reversed", "joint limits lower > upper", "link", " limits = «»(60 deg, -60 deg);", "limits"),
            ("damping_negative", "negative joint damping", "link", " damping = «»-1;", "damping"),
            ("friction_negative", "negative joint friction", "link", " friction = «»-1;", "friction"),
            ("armature_negative", "negative armature", "link", " armature = «»-1;", "armature"),
            ("contact_radius_negative", "a contact of negative radius", "link", " CONTACT k { radius = «»-1 mm; }", "radius"),
            ("timestep_zero", "a zero timestep", "timing", "duration = 10 ms; timestep = «»0 s;", "the time step must be positive"),
            ("timestep_negative", "a negative timestep", "timing", "duration = 10 ms; timestep = «»-1 ms;", "the time step must be positive"),
            ("duration_negative", "a negative duration", "timing", "duration = «»-1 s; timestep = 1 ms;", "duration"),
            ("timestep_longer_than_duration", "a timestep longer than the run", "timing", "duration = 10 ms; timestep = «»1 s;", "timestep"),
            ("log_interval_zero", "a LOG every 0 s", "experiment", " LOG l { file = \"x.csv\"; interval = «»0 s; record = bot.arm.rod.Joint_Angle; }", "interval"),
            ("log_interval_negative", "a LOG every -1 ms", "experiment", " LOG l { file = \"x.csv\"; interval = «»-1 ms; record = bot.arm.rod.Joint_Angle; }", "interval"),
            ("perturb_at_negative", "a PERTURB starting before 0", "experiment", " PERTURB p { at = «»-1 s; body = bot.trunk; force = (1, 0, 0); }", "at"),
            ("perturb_duration_negative", "a PERTURB lasting -1 s", "experiment", " PERTURB p { at = 0; duration = «»-1 s; body = bot.trunk; force = (1, 0, 0); }", "duration"),
            ("stiffness_negative", "a material of negative stiffness", "top", "MATERIAL soft { stiffness = «»-1e5 N/m; }\n", "stiffness"),
            ("material_damping_negative", "a material of negative damping", "top", "MATERIAL soft { damping = «»-10 N*s/m; }\n", "damping"),
            ("mu_static_negative", "a negative friction coefficient", "top", "MATERIAL soft { mu_static = «»-0.5; }\n", "the friction coefficients of MATERIAL 'soft' must not be negative"),
            ("mu_dynamic_negative", "a negative sliding friction coefficient", "top", "MATERIAL «»soft { mu_dynamic = -0.1; }\n", "the friction coefficients of MATERIAL 'soft' must not be negative"),
            ("adhesion_negative", "a negative adhesion", "top", "MATERIAL soft { adhesion = «»-1 N; }\n", "adhesion"),
            ("ground_normal_zero", "a ground plane without a normal", "env", "ENVIRONMENT w { GROUND g { normal = «»(0, 0, 0); } }\n", "normal"),
            ("obstacle_box_negative", "an obstacle of negative size", "env", "ENVIRONMENT w { OBSTACLE o { box = («»-1, 1, 1); } }\n", "element 1 of 'box' must be positive"),
            ("gravity_nan", "gravity computed as 0/0", "env", "const Z = 0;\nENVIRONMENT w { gravity = (0, 0, «»Z / Z); }\n", "division by zero")]:
        out.append(Case(f, name, what, runnable(**{part: text}), [("", message)], command="run", known=KNOWN.get(name)))
    ctrl_cases = [
            ("samplerate_zero", "a controller running every 0 s", dict(ctrl=" samplerate = «»0 s;"), "samplerate"),
            ("samplerate_negative", "a controller running every -1 ms", dict(ctrl=" samplerate = «»-1 ms;"), "samplerate"),
            ("delay_negative", "an input delivered before it is sampled", dict(inp=" delay = -1 ms;"), "channel 'c.angle': delay must be >= 0 s, got -0.001"),
            ("input_samplerate_negative", "an input sampled every -1 ms", dict(inp=" samplerate = «»-1 ms;"), "samplerate"),
            ("noise_negative", "a negative noise amplitude", dict(inp=" noisemodel = gaussian; noiseamplitude = -1;"), "channel 'c.angle': noiseamplitude must be >= 0, got -1"),
            ("dropout_above_one", "a dropout probability of 1.5", dict(inp=" dropout = 1.5;"), "channel 'c.angle': dropout must be a probability in [0, 1), got 1.5"),
            ("dropout_negative", "a dropout probability of -0.1", dict(inp=" dropout = -0.1;"), "channel 'c.angle': dropout must be a probability in [0, 1), got -0.1"),
            ("lowpass_negative", "a negative low-pass time constant", dict(inp=" lowpass = -1 s;"), "channel 'c.angle': lowpass time constant must be >= 0 s"),
            ("resolution_negative", "a negative quantisation step", dict(inp=" resolution = -0.1;"), "channel 'c.angle': resolution must be >= 0"),
            ("input_limits_reversed", "saturation limits reversed", dict(inp=" limits = «»(1, -1);"), "limits")]
    for name, what, parts, message in ctrl_cases:
        source = runnable() + pd(**parts)
        if "«»" not in source:  # the model compiler reports channel errors at the INPUTVAR's name
            source = source.replace("INPUTVAR angle", "INPUTVAR «»angle")
        out.append(Case(f, name, what, source, [("", message)], command="run", known=KNOWN_POSITION.get(name)))
    out.append(Case(f, "contact_radius_zero", "a contact of radius 0",
                    runnable(link=" CONTACT «»k { radius = 0 mm; }"), [("", "radius must be positive (got 0)")], command="run"))
    out.append(Case(f, "contact_radius_default", "a contact without a radius (the schema's default, 0 m, is rejected)",
                    runnable(link=" CONTACT «»k { }"), [("", "radius must be positive (got 0)")], command="run"))
    out.append(Case(f, "limits_equal", "joint limits with lower = upper",
                    runnable(link=" limits = «»(0, 0);"), [("", "must have lower < upper, got (0, 0)")], command="run"))
    out.extend(checked_later())
    return out


# Cases the model compiler gets wrong today: a known failure each, with its reason.
KNOWN = {
    "sphere_negative": "a negative sphere radius is accepted by check and run",
    "cylinder_negative": "a negative cylinder radius is accepted by check and run",
    "length_negative": "a negative length is reported as a missing inertia at the LINK, not at the value",
    "timestep_longer_than_duration": "a time step longer than the whole run is accepted",
    "log_interval_zero": "a LOG interval of 0 is accepted",
}
KNOWN_POSITION = {
    "samplerate_zero": "a controller samplerate of 0 is accepted",
}


def checked_later():
    """Errors only the model compiler reports (check runs it as run does)."""
    f = "physical"
    return [
        Case(f, "seed_fraction", "a seed that is not an integer", runnable(timing=TIMING + " seed = «»1.5;"),
             [("", "seed")]),
        Case(f, "delay_overflow", "a delay of 1e300 s (its buffer cannot be sized)",
             runnable() + pd(inp=" delay = «»1e300 s;"), [("", "delay")], command="run"),
        Case(f, "duration_overflow", "a duration of 1e300 s (more steps than a counter holds)",
             runnable(timing="duration = «»1e300 s; timestep = 1 ms;"), [("", "duration")], command="run"),
        Case(f, "sensor_class_unknown", "a SENSOR of a class no library registers",
             runnable(link=" SENSOR s { class = «»\"NoSuchSensor\"; }"), [("", "NoSuchSensor")], command="run"),
        Case(f, "record_block", "a RECORD block (not simulated yet)",
             runnable(experiment=" RECORD «»r { file = \"x.rec\"; }"), [("", "RECORD")], command="run"),
        Case(f, "panel_block", "a PANEL block (not simulated yet)",
             runnable(experiment=" PANEL «»p { c.kp; }") + pd(), [("", "PANEL")], command="run"),
        Case(f, "initial_outside_limits", "an initial angle outside the joint limits",
             runnable(link=" limits = (-10 deg, 10 deg); initial = «»45 deg;"), [("", "initial")], command="run"),
        Case(f, "check_body_mass_negative", "chitin check on a body of negative mass",
             runnable(trunk="mass = «»-1 kg; box = (10 cm, 10 cm, 2 cm);"),
             [("", "the mass of BODY 'bot.trunk' must be positive, got -1 kg")]),
        Case(f, "check_link_mass_zero", "chitin check on a link of zero mass",
             runnable(rod="dh = (0, 0, 0, 0); mass = «»0 kg; length = 10 cm;"),
             [("", "the mass of LINK 'bot.arm.rod' must be positive, got 0 kg")]),
        Case(f, "check_timestep_zero", "chitin check on a zero time step",
             runnable(timing="duration = 10 ms; timestep = «»0 s;"), [("", "the time step must be positive")]),
    ]


def all_cases():
    return (lexical() + syntax() + units() + types() + schema() + references() + templates() + includes() + consts() +
            physical())
