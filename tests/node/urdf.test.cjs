// Robots from URDF through the real package: Robot.fromUrdf, jointNames and dhDescription against
// roboticstoolbox-python's fkine / jacob0 (tests/data/urdf.json), the derived DH tables against the
// URDF chain at random q, closed-form IK on the URDF Puma, and bad URDFs refused by name.
// usage: node tests/node/urdf.test.cjs path/to/package/node/entry.cjs
'use strict';
const assert = require('assert');
const fs = require('fs');
const path = require('path');

const pkg = require(path.resolve(process.argv[2]));
const { Robot } = pkg;
const data = JSON.parse(fs.readFileSync(path.join(__dirname, '../data/urdf.json'), 'utf8'));

const maxdiff = (a, b) => { assert.strictEqual(a.length, b.length); let m = 0; for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i])); return m; };
/** Nested rows (r x c) to column-major numbers. */
const columnMajor = (rows) => { const r = rows.length, c = rows[0].length, o = new Float64Array(r * c); for (let j = 0; j < c; j++) for (let i = 0; i < r; i++) o[j * r + i] = rows[i][j]; return o; };
let seed = 12345;
const random = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
let checks = 0;

for (const r of data.robots) {
  const robot = Robot.fromUrdf(r.urdf, { base: r.base, tip: r.tip });
  assert.deepStrictEqual(robot.jointNames(), r.joints, `${r.name}: jointNames`);
  assert.strictEqual(robot.dof, r.joints.length);
  const qlim = robot.qlim();
  r.qlim.forEach(([lo, hi], i) => assert.ok(Math.abs(qlim[2 * i] - lo) < 1e-12 && Math.abs(qlim[2 * i + 1] - hi) < 1e-12, `${r.name}: qlim ${i}`));
  for (const s of r.samples) {
    assert.ok(maxdiff(robot.fkine(s.q), columnMajor(s.T)) < 1e-9, `${r.name}: fkine at ${s.q}`);
    assert.ok(maxdiff(robot.jacob0(s.q), columnMajor(s.J)) < 1e-9, `${r.name}: jacob0 at ${s.q}`);
    checks += 2;
  }
  // the derived DH tables, through new Robot, give the same pose for the same q
  for (const convention of ['standard', 'modified']) {
    const desc = robot.dhDescription(convention);
    assert.strictEqual(desc.convention, convention);
    assert.strictEqual(desc.links.length, robot.dof);
    const dh = new Robot(JSON.parse(JSON.stringify(desc)));
    for (let k = 0; k < 100; k++) {
      const q = Array.from({ length: robot.dof }, (_, i) => qlim[2 * i] + random() * (qlim[2 * i + 1] - qlim[2 * i]));
      assert.ok(maxdiff(dh.fkine(q), robot.fkine(q)) < 1e-9, `${r.name} ${convention} at ${q}`);
      checks++;
    }
    dh.free();
  }
  // description() is the standard table; it round-trips as an ordinary DH robot
  const again = new Robot(robot.description());
  assert.ok(maxdiff(again.fkine(r.samples[3].q), robot.fkine(r.samples[3].q)) < 1e-9);
  assert.deepStrictEqual(again.jointNames(), r.joints.map((_, i) => `q${i + 1}`));
  again.free();
  robot.free();
}

// closed-form IK on the URDF Puma: eight solutions, each reproducing the target
{
  const r = data.robots.find((x) => x.name === 'Puma560');
  const puma = Robot.fromUrdf(r.urdf, { base: r.base, tip: r.tip });
  const q = [0.4, -0.6, 0.3, 0.8, 0.9, -0.5];
  const T = puma.fkine(q);
  const sols = puma.ikineAll(T);
  assert.strictEqual(sols.length, 8);
  for (const s of sols) assert.ok(maxdiff(puma.fkine(s.q), T) < 1e-9);
  assert.ok(sols.some((s) => maxdiff(s.q, q) < 1e-7), 'the generating q is among them');
  puma.free();
}

// bad URDFs: an Error naming the argument and what is wrong; the module keeps working
const joint = (body, type = 'revolute') => `<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="${type}"><parent link="a"/><child link="b"/>${body}</joint></robot>`;
for (const [text, options, arg, words] of [
  ['', undefined, 'urdf', 'empty'],
  ['not xml', undefined, 'urdf', 'text outside the root element'],
  [joint('').slice(0, 70), undefined, 'urdf', 'cut off'],
  [joint('').slice(0, 120), undefined, 'urdf', 'cut off'],
  [joint('<origin xyz="0 1e999 0"/>'), undefined, 'urdf', '"1e999" is not a finite number'],
  [joint('<origin xyz="NaN 0 0"/>'), undefined, 'urdf', '"NaN" is not a finite number'],
  [joint('<axis xyz="0 0 0"/>'), undefined, 'urdf', 'the axis is zero'],
  [joint('', 'hinge'), undefined, 'urdf', 'unknown joint type "hinge"'],
  [joint('', 'floating'), undefined, 'urdf', 'floating joint'],
  ['<robot><link name="a"/><link name="b"/></robot>', undefined, 'urdf', '2 root links'],
  ['<robot><link name="a"/><link name="b"/><joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint><joint name="j2" type="fixed"><parent link="b"/><child link="a"/></joint></robot>', undefined, 'urdf', 'cycle'],
  ['<robot><link name="a"/><joint name="j" type="fixed"><parent link="a"/><child link="gone"/></joint></robot>', undefined, 'urdf', 'child link "gone"'],
  [joint(''), { tip: 'nowhere' }, 'options.tip', '"nowhere" is not a link'],
  [joint(''), { tpi: 'b' }, 'options.tpi', 'unknown field'],
  [data.robots[0].urdf, undefined, 'options.tip', 'leaves'],
  [42, undefined, 'urdf', 'must be a string'],
  [' '.repeat(100 * 1024 * 1024), undefined, 'urdf', 'at most'],
]) {
  assert.throws(() => Robot.fromUrdf(text, options), (e) => {
    assert.ok(e instanceof Error && !(e instanceof WebAssembly.RuntimeError), String(e));
    assert.ok(e.message.startsWith(arg) && e.message.includes(words), `"${e.message.slice(0, 200)}" should name ${arg} and say ${words}`);
    return true;
  });
  checks++;
}
const ok = Robot.fromUrdf(joint('<origin xyz="0 0 0.5"/><axis xyz="0 0 1"/>'));
assert.deepStrictEqual(ok.jointNames(), ['j']);
const T = ok.fkine([Math.PI / 2]);
assert.ok(Math.abs(T[14] - 0.5) < 1e-15 && Math.abs(T[1] - 1) < 1e-15, 'a joint about z at height 0.5');

console.log(`urdf.test: ${checks} checks; fkine and jacob0 of the three URDF robots match roboticstoolbox to 1e-9, both derived DH tables reproduce them, bad URDFs are refused by name`);
