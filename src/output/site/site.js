// quatlesson: a lesson in the official Rerun web viewer, step by step.
"use strict";
(function () {
  const canvas = document.getElementById("viewer");
  let text = document.getElementById("text");
  let steps = readSteps();
  function readSteps() {
    return Array.from(document.querySelectorAll("#text > .step")).map(function (section, index) {
      return { index: index, section: section, start: Number(section.dataset.start), end: Number(section.dataset.end) };
    });
  }
  function links() { return Array.from(document.querySelectorAll(".stepbar a[data-step]")); }
  const NS = 1e9; // the `time` timeline counts nanoseconds
  // A time in seconds on the timeline, rounded as the recording rounds it: truncated, a step
  // that starts at 149.0909… s would be shown a nanosecond early, with the step before's text.
  function ns(seconds) { return Math.round(seconds * NS); }

  // ---- Answers, checked as `quatlesson quiz` checks them. ----

  // The answer forms `quiz` names: numbers, angles (90deg, 90°, pi/2 rad), vectors (x, y, z),
  // quaternions (w, x, y, z) and complex numbers (a, b), with + − · / ^, sqrt, sin, cos, tan,
  // pi and tau. Anything else is not read.
  function readAnswer(source) {
    const tokens = [];
    const re = /\s*(?:(\d+(?:\.\d*)?(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)|([A-Za-z_]\w*|°)|(\S))/gy;
    let m;
    re.lastIndex = 0;
    while (re.lastIndex < source.length && (m = re.exec(source)) !== null) {
      if (m[0].trim() === "") break;
      const at = m.index + m[0].length - m[0].trimStart().length;
      if (m[1] !== undefined) tokens.push({ kind: "number", value: Number(m[1]), start: at, end: re.lastIndex });
      else if (m[2] !== undefined) tokens.push({ kind: "word", value: m[2], start: at, end: re.lastIndex });
      else tokens.push({ kind: "symbol", value: m[3], start: at, end: re.lastIndex });
    }
    let position = 0;
    const UNITS = { deg: Math.PI / 180, "°": Math.PI / 180, degrees: Math.PI / 180, rad: 1, radians: 1 };
    function fail(message) { throw new Error(message); }
    function peek() { return tokens[position]; }
    function eat(symbol) {
      const token = peek();
      if (token && token.kind === "symbol" && token.value === symbol) { position += 1; return true; }
      return false;
    }
    function unitOf(value) {
      const token = peek();
      if (!token || token.kind !== "word" || !(token.value in UNITS)) return value;
      position += 1;
      if (value.kind === "an angle") fail("a unit twice");
      if (value.kind !== "a number") fail("a unit on something that is not a number");
      return { kind: "an angle", c: [value.c[0] * UNITS[token.value]] };
    }
    function withUnit() { return unitOf(sum()); }
    function sum() {
      let value = product();
      for (;;) {
        if (eat("+")) value = arith("+", value, product());
        else if (eat("-") || eat("−")) value = arith("-", value, product());
        else return value;
      }
    }
    function product() {
      let value = unary();
      for (;;) {
        if (eat("*") || eat("·")) value = arith("*", value, unary());
        else if (eat("/")) value = arith("/", value, unary());
        else return value;
      }
    }
    function unary() {
      if (eat("-") || eat("−")) return arith("*", { kind: "a number", c: [-1] }, unary());
      if (eat("+")) return unary();
      return power();
    }
    function power() {
      const base = atom();
      if (eat("^")) return arith("^", base, unary());
      return base;
    }
    function atom() {
      const token = peek();
      if (!token) fail("an answer that ends too soon");
      if (token.kind === "number") {
        position += 1;
        const value = { kind: "a number", c: [token.value] };
        const next = peek();
        if (next && next.kind === "word" && next.start === token.end && next.value in UNITS) return unitOf(value);
        if (next && next.kind === "word" && next.start === token.end) fail("a number run into a word");
        return value;
      }
      if (eat("(")) {
        const items = [withUnit()];
        while (eat(",")) items.push(withUnit());
        if (!eat(")")) fail("a bracket not closed");
        return tuple(items);
      }
      if (token.kind === "word") {
        position += 1;
        if (token.value === "pi") return { kind: "a number", c: [Math.PI] };
        if (token.value === "tau") return { kind: "a number", c: [2 * Math.PI] };
        const functions = { sqrt: Math.sqrt, sin: Math.sin, cos: Math.cos, tan: Math.tan };
        if (token.value in functions && eat("(")) {
          const argument = withUnit();
          if (!eat(")")) fail("a bracket not closed");
          if (argument.kind !== "a number" && !(argument.kind === "an angle" && token.value !== "sqrt")) {
            fail(token.value + " of " + argument.kind);
          }
          return { kind: "a number", c: [functions[token.value](argument.c[0])] };
        }
        fail("a name this page does not know: " + token.value);
      }
      fail("an answer it cannot read at “" + token.value + "”");
    }
    function tuple(items) {
      if (items.length === 1) return items[0];
      const numbers = items.every(function (v) { return v.kind === "a number"; });
      const angles = items.every(function (v) { return v.kind === "an angle"; });
      const c = items.map(function (v) { return v.c[0]; });
      if (numbers && items.length === 2) return { kind: "a quaternion", c: [c[0], c[1], 0, 0] };
      if (numbers && items.length === 3) return { kind: "a vector", c: c };
      if (numbers && items.length === 4) return { kind: "a quaternion", c: c };
      if (angles && items.length === 3) return { kind: "three angles", c: c };
      fail("a list of values this page does not read");
    }
    function arith(op, a, b) {
      const n = function (x) { return { kind: "a number", c: [x] }; };
      const same = a.kind === b.kind;
      const scalar = function (v) { return v.kind === "a number"; };
      if (scalar(a) && scalar(b)) {
        const x = a.c[0], y = b.c[0];
        return n(op === "+" ? x + y : op === "-" ? x - y : op === "*" ? x * y : op === "/" ? x / y : Math.pow(x, y));
      }
      if (op === "^") fail("a power of " + a.kind);
      if ((op === "+" || op === "-") && same && a.kind !== "a number") {
        return { kind: a.kind, c: a.c.map(function (x, i) { return op === "+" ? x + b.c[i] : x - b.c[i]; }) };
      }
      // A number scales a vector, a quaternion or angles, as the language does: −(0, 0, 0, 1) is −k.
      if (op === "*" && scalar(a)) return { kind: b.kind, c: b.c.map(function (x) { return a.c[0] * x; }) };
      if (op === "*" && scalar(b)) return { kind: a.kind, c: a.c.map(function (x) { return x * b.c[0]; }) };
      if (op === "/" && scalar(b)) return { kind: a.kind, c: a.c.map(function (x) { return x / b.c[0]; }) };
      if (op === "/" && a.kind === "an angle" && b.kind === "an angle") return n(a.c[0] / b.c[0]);
      fail("this page cannot work out " + a.kind + " " + op + " " + b.kind);
    }
    if (tokens.length === 0) fail("no answer");
    const value = withUnit();
    if (position < tokens.length) fail("more after the answer, at “" + tokens[position].value + "”");
    return value;
  }

  // ---- `ask … accept CONDITION`: the condition's tree, worked out as `quiz` works it out
  // (eval/condition.rs): values are { kind, c } with angles in radians and quaternions
  // (w, x, y, z); every operation is the language's.

  function Refusal(reason) { this.reason = reason; }
  function refuse(reason) { throw new Refusal(reason); }
  const NUMBER = "a number", ANGLE = "an angle", VECTOR = "a vector", QUAT = "a quaternion";
  function v(kind, c) { return { kind: kind, c: c }; }
  function asQuat(x) {
    if (x.kind === QUAT) return x.c;
    if (x.kind === NUMBER) return [x.c[0], 0, 0, 0];
    if (x.kind === VECTOR) return [0, x.c[0], x.c[1], x.c[2]];
    return null;
  }
  function qmul(a, b) {
    return [
      a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
      a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
      a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
      a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ];
  }
  function dot(a, b) { return a.reduce(function (sum, x, i) { return sum + x * b[i]; }, 0); }
  function length(a) { return Math.sqrt(dot(a, a)); }
  function scale(a, s) { return a.map(function (x) { return x * s; }); }
  function conj(q) { return [q[0], -q[1], -q[2], -q[3]]; }
  function inverse(q) { return scale(conj(q), 1 / dot(q, q)); }
  function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
  function sandwich(q, p) { return qmul(qmul(q, [0, p[0], p[1], p[2]]), inverse(q)).slice(1); }
  function angleBetween(a, b) { return Math.atan2(length(cross(a, b)), dot(a, b)); }
  function rotationAngle(a, b) {
    const near = dot(a, b) < 0 ? scale(b, -1) : b;
    const p = scale(a, 1 / length(a)), q = scale(near, 1 / length(near));
    return 4 * Math.atan2(length(p.map(function (x, i) { return x - q[i]; })), length(p.map(function (x, i) { return x + q[i]; })));
  }
  function unitQuat(x) {
    const q = x.kind === QUAT ? x.c : [x.c[0], 0, 0, 0];
    const norm = length(q);
    // Within a student's rounding of unit length, as eval/condition.rs takes it.
    if (Math.abs(norm - 1) > 0.01) refuse("`angle` needs a rotation's quaternion, of length 1, and this one has length " + written(v(NUMBER, [norm])));
    return q.map(function (x) { return x / norm; });
  }
  function binary(op, a, b) {
    const A = a.kind, B = b.kind;
    const x = a.c, y = b.c;
    const zip = function (f) { return x.map(function (xi, i) { return f(xi, y[i]); }); };
    const cannot = function () { refuse("the language does not combine " + A + " " + op + " " + B); };
    if (op === "+" || op === "-") {
      const sign = op === "+" ? 1 : -1;
      if (A === B && A !== QUAT) return v(A, zip(function (p, q) { return p + sign * q; }));
      if (A === ANGLE || B === ANGLE) cannot();
      const p = asQuat(a), q = asQuat(b);
      return v(QUAT, p.map(function (pi, i) { return pi + q[i] * sign; }));
    }
    if (op === "*") {
      if (A === NUMBER && B === NUMBER) return v(NUMBER, [x[0] * y[0]]);
      if ((A === ANGLE && B === NUMBER) || (A === NUMBER && B === ANGLE)) return v(ANGLE, [x[0] * y[0]]);
      if (A === ANGLE && B === ANGLE) cannot();
      if ((A === NUMBER || A === ANGLE) && (B === VECTOR || B === QUAT)) return v(B, scale(y, x[0]));
      if ((B === NUMBER || B === ANGLE) && (A === VECTOR || A === QUAT)) return v(A, scale(x, y[0]));
      return v(QUAT, qmul(asQuat(a), asQuat(b)));
    }
    if (A === NUMBER && B === NUMBER) return v(NUMBER, [x[0] / y[0]]);
    if (A === ANGLE && B === NUMBER) return v(ANGLE, [x[0] / y[0]]);
    if (A === ANGLE && B === ANGLE) return v(NUMBER, [x[0] / y[0]]);
    if (A === VECTOR && B === NUMBER) return v(VECTOR, x.map(function (xi) { return xi / y[0]; }));
    if (A === ANGLE || B === ANGLE) cannot();
    if (B === NUMBER) return v(QUAT, asQuat(a).map(function (xi) { return xi / y[0]; }));
    const q = asQuat(b);
    if (dot(q, q) > 0) return v(QUAT, qmul(asQuat(a), inverse(q)));
    return v(NUMBER, [NaN]);
  }
  function apply(name, args) {
    const a = args[0], b = args[1];
    const quat = function (x) { const q = asQuat(x); if (!q) refuse("expected a quaternion, found " + x.kind); return q; };
    switch (name) {
      case "rotate": return v(VECTOR, sandwich(quat(a), b.c));
      case "dot": return a.kind === VECTOR && b.kind === VECTOR ? v(NUMBER, [dot(a.c, b.c)]) : v(NUMBER, [dot(asQuat(a), asQuat(b))]);
      case "cross": return v(VECTOR, cross(a.c, b.c));
      case "norm": return v(NUMBER, [length(a.kind === VECTOR ? a.c : quat(a))]);
      case "normalize": {
        const c = a.kind === VECTOR ? a.c : quat(a);
        const what = a.kind === VECTOR ? "vector" : "quaternion";
        if (length(c) < 1e-12) refuse("a " + what + " of length below 1e-12 has no direction");
        const unit = a.kind === VECTOR ? c.map(function (x) { return x / length(c); }) : scale(c, 1 / length(c));
        return v(a.kind === VECTOR ? VECTOR : QUAT, unit);
      }
      case "angle":
        if (args.length === 1) return v(ANGLE, [rotationAngle([1, 0, 0, 0], unitQuat(a))]);
        if (a.kind === VECTOR) {
          if (length(a.c) < 1e-12 || length(b.c) < 1e-12) refuse("a vector of length below 1e-12 has no direction");
          return v(ANGLE, [angleBetween(a.c, b.c)]);
        }
        if (a.kind === QUAT && b.kind === QUAT) return v(ANGLE, [rotationAngle(a.c, b.c)]);
        return v(ANGLE, [rotationAngle(unitQuat(a), unitQuat(b))]);
      case "inv": {
        const q = quat(a);
        if (dot(q, q) === 0) refuse("it divides by zero");
        return v(QUAT, inverse(q));
      }
      case "conj": return v(QUAT, conj(quat(a)));
      default: refuse("this page does not know `" + name + "`");
    }
  }
  const COMPONENTS = { "a vector": ["x", "y", "z"], "a quaternion": ["w", "x", "y", "z"] };
  // A term: ["value", kind, c], ["answer"], ["neg", t], [op, t, t], ["call", name, [t…]],
  // ["component", t, name].
  function termValue(term, answer) {
    let value;
    switch (term[0]) {
      case "value": value = v(term[1], term[2]); break;
      case "answer": value = answer; break;
      case "neg": { const x = termValue(term[1], answer); value = v(x.kind, scale(x.c, -1)); break; }
      case "call": value = apply(term[1], term[2].map(function (t) { return termValue(t, answer); })); break;
      case "component": {
        const x = termValue(term[1], answer);
        const at = (COMPONENTS[x.kind] || []).indexOf(term[2]);
        if (at < 0) refuse(x.kind + " has no component `" + term[2] + "`");
        value = v(NUMBER, [x.c[at]]);
        break;
      }
      default: value = binary(term[0], termValue(term[1], answer), termValue(term[2], answer));
    }
    if (!value.c.every(Number.isFinite)) refuse("it divides by zero");
    return value;
  }
  // A value as the condition's messages write it (eval/condition.rs's `written`).
  function written(x) {
    const number = function (n) { return magnitude(n).replace(/-/g, "−"); };
    if (x.kind === ANGLE) return number(x.c[0] * 180 / Math.PI) + "°";
    if (x.kind === NUMBER) return number(x.c[0]);
    return "(" + x.c.map(number).join(", ") + ")";
  }
  // How far past a bound a comparison may be and still count as at it (eval/condition.rs's
  // ROUNDING).
  const ROUNDING = 1e-9;
  function slack(bound) { return ROUNDING * Math.max(Math.abs(bound), 1); }
  // Whether every comparison of the condition holds for `answer`; if not, why, for the first
  // that does not (eval/condition.rs's `judge` and `explain`).
  function judgeCondition(condition, answer) {
    for (const clause of condition.clauses) {
      const text = "`" + clause.text + "`";
      let left, right;
      try {
        left = termValue(clause.left.term, answer);
        right = termValue(clause.right.term, answer);
      } catch (error) {
        if (!(error instanceof Refusal)) throw error;
        return { verdict: "refused", why: "with your answer, " + text + " cannot be worked out: " + error.reason };
      }
      let sides = "with your answer, `" + clause.left.text + "` is " + written(left);
      if (!clause.right.literal) sides += " and `" + clause.right.text + "` is " + written(right);
      if (clause.compare === "=") {
        // A number stands for the real quaternion beside a quaternion, as `expect` compares.
        let p = left.c, q = right.c;
        if (left.kind !== right.kind) { p = asQuat(left); q = asQuat(right); }
        let by = 0;
        p.forEach(function (x, i) { const d = Math.abs(x - q[i]); by = Number.isNaN(d) || Number.isNaN(by) ? NaN : Math.max(by, d); });
        if (by <= clause.tolerance + slack(clause.tolerance)) continue;
        const units = function (x) { return written(v(left.kind === ANGLE ? ANGLE : NUMBER, [x])); };
        const component = left.c.length > 1 ? " in a component" : "";
        return { verdict: "refused", by: by, why: sides + ": they differ by " + units(by) + component + ", and must agree within " + units(clause.tolerance) };
      }
      const a = left.c[0], b = right.c[0];
      const holds = clause.compare === "<" ? a < b - slack(b) : a > b + slack(b);
      if (!holds) return { verdict: "refused", why: sides + ", so " + text + " does not hold" };
    }
    return { verdict: "right" };
  }

  // `quatlesson quiz`'s verdict on `given` (its text) for the question of `form`.
  function judge(question, given) {
    let value;
    try {
      value = readAnswer(given);
    } catch (error) {
      return { verdict: "unreadable", reason: error.message };
    }
    const answer = { kind: question.kind, c: question.answer };
    if (answer.kind === "an angle" && value.kind === "a number") value = { kind: "an angle", c: [value.c[0] * Math.PI / 180] };
    if (answer.kind === "three angles" && value.kind === "a vector") {
      value = { kind: "three angles", c: value.c.map(function (x) { return x * Math.PI / 180; }) };
    }
    if (answer.kind === "a quaternion" && value.kind === "a number") value = { kind: "a quaternion", c: [value.c[0], 0, 0, 0] };
    if (answer.kind !== value.kind) return { verdict: "wrong kind", given: value.kind, expected: answer.kind };
    if (question.accept) return judgeCondition(question.accept, value);
    const difference = function (sign) {
      let worst = 0;
      for (let i = 0; i < answer.c.length; i += 1) {
        const d = Math.abs(answer.c[i] - sign * value.c[i]);
        if (Number.isNaN(d) || Number.isNaN(worst)) return NaN;
        worst = Math.max(worst, d);
      }
      return worst;
    };
    if (difference(1) <= question.tolerance) return { verdict: "right" };
    if (answer.kind === "a quaternion" && difference(-1) <= question.tolerance) return { verdict: "other sign" };
    let worst = 0;
    answer.c.forEach(function (x, i) { if (Math.abs(x - value.c[i]) > Math.abs(answer.c[worst] - value.c[worst])) worst = i; });
    const length = answer.kind === "a quaternion" ? Math.hypot.apply(null, value.c) : null;
    return { verdict: "wrong", by: difference(1), component: worst, length: length };
  }

  // A number as `quatlesson` writes a magnitude: six decimals at most, or 1.4e-7.
  function magnitude(x) {
    if (x === 0 || (Math.abs(x) >= 1e-3 && Math.abs(x) < 1e6)) {
      return x.toFixed(6).replace(/0+$/, "").replace(/\.$/, "").replace(/^-(0(\.0*)?)$/, "$1");
    }
    return x.toExponential(1).replace(".0e", "e").replace("e+", "e");
  }

  function questionOf(form) {
    return {
      kind: form.dataset.kind,
      answer: form.dataset.answer.split(" ").map(Number),
      tolerance: Number(form.dataset.tolerance),
      degrees: form.dataset.degrees === "true",
      short: form.dataset.short,
      hint: form.dataset.hint,
      accept: form.dataset.accept ? JSON.parse(form.dataset.accept) : null,
    };
  }

  function inUnits(question, x) {
    return question.degrees ? magnitude(x * 180 / Math.PI) + "°" : magnitude(x);
  }

  // What the page says to an answer: the words of `quiz`.
  function say(question, result, tries) {
    const last = tries >= 3;
    const reveal = question.accept
      ? "One answer is " + question.short + ": any answer for which `" + question.accept.text + "` holds is right."
      : "The answer is " + question.short + ".";
    const hint = last ? reveal : question.hint ? "Hint: " + question.hint + " Try again." : "Try again.";
    switch (result.verdict) {
      case "right":
        if (question.accept) {
          return { right: true, text: "Right. With your answer, `" + question.accept.text + "` holds. The lesson's own answer is " + question.short + "." };
        }
        return { right: true, text: "Right." };
      case "refused": return { right: false, text: "Not quite: " + result.why + ". " + hint };
      case "other sign": return { right: true, text: "Right. You gave −q: it is the same rotation, because the sandwich (−q) v (−q)⁻¹ equals q v q⁻¹, so q and −q turn every vector alike. The lesson's answer is " + question.short + "." };
      case "wrong": {
        const names = { "a vector": ["x", "y", "z"], "a quaternion": ["w", "x", "y", "z"] };
        const what = names[question.kind] ? "its " + names[question.kind][result.component] + " component"
          : question.kind === "three angles" ? "its " + ["first", "second", "third"][result.component] + " angle" : "it";
        let text = "Not quite: " + what + " is off by " + inUnits(question, result.by) + "; an answer within "
          + inUnits(question, question.tolerance) + " of the lesson's counts as right.";
        if (result.length !== null && Math.abs(result.length - 1) > Math.max(question.tolerance, 1e-3)) {
          text += " A rotation's quaternion has length 1; this one has length " + magnitude(result.length) + ".";
        }
        return { right: false, text: text + " " + hint };
      }
      case "wrong kind": return { right: false, text: "That is " + result.given + ", but the answer is " + result.expected + ". " + hint };
      default: return { right: false, text: "That is not a value I can read (" + result.reason + "); try again." };
    }
  }

  // `text` in `element`, its `…` spans as code, as quiz's Markdown-like words mean them; built
  // as nodes, so nothing in it is read as HTML.
  function showWithCode(element, text) {
    element.replaceChildren();
    text.split("`").forEach(function (piece, i) {
      if (i % 2 === 0) element.append(piece);
      else element.appendChild(document.createElement("code")).textContent = piece;
    });
  }

  // Answers are checked wherever their form is: the text may be replaced by a new version.
  document.addEventListener("submit", function (event) {
    const form = event.target.closest ? event.target.closest("form.question") : null;
    if (!form) return;
    event.preventDefault();
    const input = form.elements.answer;
    const given = input.value.trim();
    if (given === "") return;
    const question = questionOf(form);
    const result = judge(question, given);
    const tries = Number(form.dataset.tries || 0) + (result.verdict === "unreadable" ? 0 : 1);
    form.dataset.tries = String(tries);
    const said = say(question, result, tries);
    const verdict = form.querySelector(".verdict");
    showWithCode(verdict, said.text);
    verdict.scrollIntoView({ block: "nearest" });
    form.classList.toggle("right", said.right);
    form.classList.toggle("wrong", !said.right);
    form.dataset.verdict = result.verdict;
    draw(form, given, result);
  });

  let answersOpen = false;
  // With a quatlesson server, a vector or quaternion answer is drawn in the scene beside the
  // lesson's own, labelled "your answer": the server records it into the lesson's recording.
  function draw(form, given, result) {
    if (!canvas || !canvas.dataset.answers || !handle || result.verdict === "unreadable") return;
    const kind = form.dataset.kind;
    if (kind !== "a vector" && kind !== "a quaternion") return;
    const url = new URL(canvas.dataset.answers + form.id + ".rrd?answer=" + encodeURIComponent(given), window.location.href);
    fetch(url, { cache: "no-store" })
      .then(function (response) { return response.status === 200 ? response.arrayBuffer() : null; })
      .then(function (bytes) {
        if (!bytes) return;
        if (!answersOpen) {
          handle.open_channel("answers", "your answers");
          answersOpen = true;
        }
        handle.send_rrd_to_channel("answers", new Uint8Array(bytes));
      })
      .catch(function () {});
    // Through a channel of the page's into the open recording: a receiver of its own would
    // close the lesson (the viewer 0.36.3 takes a second source of one recording for a new one).
  }

  // ---- Steps. ----

  let current = -1;
  let handle = null;
  let recordingId = null;
  let playing = null; // the step whose motion plays, while it does
  let pending = null; // what to show once the viewer has the recording

  function stepFromHash() {
    const match = /^#step-(\d+)$/.exec(window.location.hash);
    return match ? Math.min(Number(match[1]), steps.length - 1) : null;
  }

  // Shows step `k` in the bar and the text; `how` is "play" (its motion from its start),
  // "jump" (its end state at once) or "follow" (the viewer is already there).
  function show(k, how, push) {
    if (steps.length === 0) return;
    k = Math.max(0, Math.min(steps.length - 1, k));
    if (push && k !== current) window.history.pushState({ step: k }, "", "#step-" + k);
    current = k;
    links().forEach(function (link, i) {
      if (i !== k) {
        link.removeAttribute("aria-current");
        return;
      }
      link.setAttribute("aria-current", "step");
      // The current step in sight in the bar, which scrolls sideways when the steps are many.
      const bar = link.closest("ol");
      const left = link.offsetLeft - bar.offsetLeft;
      if (left < bar.scrollLeft || left + link.offsetWidth > bar.scrollLeft + bar.clientWidth) {
        bar.scrollLeft = Math.max(0, left - bar.clientWidth / 3);
      }
    });
    steps.forEach(function (step, i) { step.section.classList.toggle("current", i === k); });
    if (how !== "follow") reveal("smooth");
    const prev = document.getElementById("step-prev");
    const next = document.getElementById("step-next");
    if (prev) prev.disabled = k === 0;
    if (next) next.disabled = k === steps.length - 1;
    if (how !== "follow") drive(k, how);
  }

  // The current step's text in sight, at the top of the text beside the viewer.
  function reveal(behavior) {
    if (!text || current < 0) return;
    text.scrollTo({ top: steps[current].section.offsetTop - text.offsetTop, behavior: behavior });
  }
  window.addEventListener("resize", function () { reveal("auto"); });

  // Moves the viewer's time to step `k`: plays its motion, or shows its end at once.
  function drive(k, how) {
    if (!ready()) {
      pending = { k: k, how: how };
      return;
    }
    const step = steps[k];
    handle.set_active_timeline(recordingId, "time");
    if (how === "play" && step.end > step.start) {
      handle.set_time_for_timeline(recordingId, "time", ns(step.start));
      handle.set_playing(recordingId, true);
      playing = k;
      window.requestAnimationFrame(watchPlay);
    } else {
      playing = null;
      handle.set_playing(recordingId, false);
      handle.set_time_for_timeline(recordingId, "time", ns(step.end));
    }
  }

  // Stops the motion at its step's end.
  function watchPlay() {
    if (playing === null || !ready()) return;
    const step = steps[playing];
    const time = handle.get_time_for_timeline(recordingId, "time");
    if (time === undefined || time === null || time >= ns(step.end) || !handle.get_playing(recordingId)) {
      handle.set_playing(recordingId, false);
      handle.set_time_for_timeline(recordingId, "time", ns(step.end));
      playing = null;
      return;
    }
    window.requestAnimationFrame(watchPlay);
  }

  function ready() {
    if (!handle) return false;
    if (!recordingId) recordingId = handle.get_active_recording_id() || null;
    if (!recordingId) return false;
    const range = handle.get_timeline_time_range(recordingId, "time");
    return Boolean(range);
  }

  // The step the viewer's own cursor is in, when a student drags it.
  function stepAtCursor() {
    const timeline = handle.get_active_timeline(recordingId);
    const time = handle.get_time_for_timeline(recordingId, timeline || "time");
    if (time === undefined || time === null) return null;
    if (timeline === "step") return Math.round(time);
    if (timeline !== "time") return null;
    let k = 0;
    while (k + 1 < steps.length && ns(steps[k + 1].start) <= time + 1) k += 1;
    return k;
  }

  function follow() {
    if (ready()) {
      if (pending) {
        const asked = pending;
        pending = null;
        drive(asked.k, asked.how);
      } else if (playing === null) {
        const k = stepAtCursor();
        if (k !== null && k !== current && k < steps.length) {
          show(k, "follow", false);
          window.history.replaceState({ step: k }, "", "#step-" + k);
        }
      }
    }
    window.setTimeout(follow, 200);
  }

  function go(k) {
    if (k === current) return show(k, "play", false);
    show(k, k > current ? "play" : "jump", true);
  }

  // A live page follows the presenter, whose step the server says; it never moves the viewer.
  const live = Boolean(canvas && canvas.dataset.live);
  if (live && canvas.dataset.steps) {
    const followPresenter = function () {
      fetch(canvas.dataset.steps, { cache: "no-store" })
        .then(function (response) { return response.json(); })
        .then(function (state) { if (state.step !== current && state.step < steps.length) show(state.step, "follow", false); })
        .catch(function () {})
        .finally(function () { window.setTimeout(followPresenter, 500); });
    };
    followPresenter();
  }
  if (steps.length > 0 && !live) {
    document.addEventListener("click", function (event) {
      const link = event.target.closest ? event.target.closest(".stepbar a[data-step]") : null;
      if (!link) return;
      event.preventDefault();
      go(Number(link.dataset.step));
    });
    const prev = document.getElementById("step-prev");
    const next = document.getElementById("step-next");
    if (prev) prev.addEventListener("click", function () { go(current - 1); });
    if (next) next.addEventListener("click", function () { go(current + 1); });
    window.addEventListener("popstate", function () {
      const k = stepFromHash();
      show(k === null ? 0 : k, k === current + 1 ? "play" : "jump", false);
    });
    let typed = "";
    let typedAt = 0;
    // On the window, before the viewer's canvas takes them: the arrows and numbers are the
    // lesson's, wherever the focus is but in a box being typed in.
    window.addEventListener("keydown", function (event) {
      const target = event.target;
      if (target && (target.tagName === "INPUT" || target.tagName === "TEXTAREA" || target.isContentEditable)) return;
      if (event.ctrlKey || event.metaKey || event.altKey) return;
      let k = null;
      if (event.key === "ArrowRight") k = current + 1;
      else if (event.key === "ArrowLeft") k = current - 1;
      else if (/^[0-9]$/.test(event.key)) {
        const now = Date.now();
        typed = now - typedAt < 800 ? typed + event.key : event.key;
        typedAt = now;
        if (Number(typed) < steps.length) k = Number(typed);
      } else if (event.key === "Escape" && document.body.classList.contains("presenting")) {
        document.getElementById("present").click();
      }
      if (k === null) return;
      event.preventDefault();
      event.stopPropagation();
      go(k);
    }, true);
    const first = stepFromHash();
    document.body.classList.add("stepping");
    // `#step-K` names the step, not a place to scroll the page to: the text scrolls instead. The
    // address loses it until the page has loaded, so that the browser does not scroll to it.
    if ("scrollRestoration" in window.history) window.history.scrollRestoration = "manual";
    if (first !== null) {
      const address = window.location.pathname + window.location.search;
      window.history.replaceState({ step: first }, "", address);
      window.addEventListener("load", function () {
        window.history.replaceState({ step: first }, "", address + "#step-" + current);
        window.scrollTo(0, 0);
      });
    }
    show(first === null ? 0 : first, first === null ? "jump" : "play", false);
  }

  // ---- The viewer. ----

  const present = document.getElementById("present");
  if (present) {
    present.addEventListener("click", function () {
      const on = !document.body.classList.contains("presenting");
      document.body.classList.toggle("presenting", on);
      present.setAttribute("aria-pressed", String(on));
      window.requestAnimationFrame(function () { reveal("auto"); });
      if (on && document.documentElement.requestFullscreen) document.documentElement.requestFullscreen().catch(function () {});
      if (!on && document.fullscreenElement) document.exitFullscreen().catch(function () {});
    });
    document.addEventListener("fullscreenchange", function () {
      if (!document.fullscreenElement && document.body.classList.contains("presenting")) {
        document.body.classList.remove("presenting");
        present.setAttribute("aria-pressed", "false");
      }
    });
  }

  if (!canvas) {
    window.quatlesson = { judge: function (form, given) { return judge(questionOf(form), given); } };
    return;
  }
  const status = document.getElementById("viewer-status");
  // The viewer needs the recording's absolute address; the page's own gives it. A live page
  // follows the session's stream through the server it came from, which only reads it.
  let recording = canvas.dataset.live
    ? "rerun+http://" + window.location.host + "/proxy"
    : new URL(canvas.dataset.recording, window.location.href).href;
  const wasm = new URL(canvas.dataset.wasm, window.location.href);
  const query = new URLSearchParams(window.location.search);

  wasm_bindgen({ module_or_path: wasm })
    .then(function () {
      const viewer = new wasm_bindgen.WebHandle({
        url: [recording],
        hide_welcome_screen: true,
        enable_history: false,
        // The light theme, as the page is: the web viewer 0.36.3 takes the system's theme on a
        // browser's first visit whatever it is asked, so the labels' colours read on both.
        theme: query.get("theme") || "light",
        render_backend: query.get("renderer") || undefined,
      });
      return viewer.start(canvas).then(function () {
        handle = viewer;
        window.quatlesson = {
          handle: viewer,
          recording: function () { return recording; },
          step: function () { return current; },
          spans: steps.map(function (s) { return [s.start, s.end]; }),
          judge: function (form, given) { return judge(questionOf(form), given); },
        };
        status.hidden = true;
        // A student's view: the 3D view, the narration and the plots, without the viewer's own
        // panels; "Full viewer" shows them.
        if (steps.length > 0 && !live) {
          viewer.override_panel_state("top", "hidden");
          viewer.override_panel_state("blueprint", "hidden");
          viewer.override_panel_state("selection", "hidden");
          viewer.override_panel_state("time", "collapsed");
          viewer.toggle_panel_overrides(true);
          const full = document.getElementById("full-viewer");
          if (full) {
            full.addEventListener("click", function () {
              const on = full.getAttribute("aria-pressed") !== "true";
              viewer.toggle_panel_overrides(!on);
              full.setAttribute("aria-pressed", String(on));
            });
          }
          follow();
        }
        if (canvas.dataset.watch) {
          watch(viewer, canvas.dataset.watch);
        }
      });
    })
    .catch(function (error) {
      status.textContent = "The viewer could not start (" + error + "). The lesson's text is beside it.";
    });

  // Asks the server, every half second, which version of the lesson it has; shows a new one
  // as soon as it is made, the errors of a lesson that no longer checks, or that it was removed.
  function watch(viewer, path) {
    let version = null;
    const errors = document.getElementById("watch-errors");
    function ask() {
      fetch(path, { cache: "no-store" })
        .then(function (response) { return response.json(); })
        .then(function (state) {
          const message = state.removed ? "This lesson was removed: its file was deleted." : state.errors;
          errors.hidden = !message;
          errors.textContent = message || "";
          if (version !== null && state.version !== version && !state.removed) {
            const next = new URL(canvas.dataset.recording, window.location.href);
            next.searchParams.set("v", state.version);
            viewer.remove_receiver(recording);
            recording = next.href;
            recordingId = null;
            viewer.add_receiver(recording);
            refreshText();
          }
          version = state.version;
        })
        .catch(function () {})
        .finally(function () { window.setTimeout(ask, 500); });
    }
    ask();
  }

  // The lesson's text, from the new page.
  function refreshText() {
    fetch(window.location.href, { cache: "no-store" })
      .then(function (response) { return response.text(); })
      .then(function (html) {
        const page = new DOMParser().parseFromString(html, "text/html");
        // The title may have changed: the heading, and the tab.
        document.title = page.title;
        for (const selector of ["#text", ".stepbar ol", "body > header h1"]) {
          const fresh = page.querySelector(selector);
          const old = document.querySelector(selector);
          if (fresh && old) old.replaceWith(fresh);
        }
        text = document.getElementById("text");
        steps = readSteps();
        show(Math.min(Math.max(current, 0), steps.length - 1), "follow", false);
      })
      .catch(function () {});
  }
})();
