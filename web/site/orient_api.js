// orient in the page: the WebAssembly module (web/src/bindings.cpp) and a thin wrapper over it.
// The module runs the command line's own `orient convert` on text in memory, so every number
// the page shows is the text `orient convert` prints for the same input (docs/web.md).
import createOrient from './orient.mjs';

// The representations the page reads out, with how many numbers each has.
export const READOUTS = [
  { name: 'wxyz', count: 4 },
  { name: 'xyzw', count: 4 },
  { name: 'matrix', count: 9 },
  { name: 'axis-angle', count: 4 },
  { name: 'rotvec', count: 3 },
];

export class Orient {
  constructor(module) {
    this.module = module;
    const names = module.conventions();
    this.conventions = [];
    for (let i = 0; i < names.size(); ++i) this.conventions.push(names.get(i));
    names.delete();
    // Other tools' Euler conventions (orient/conventions.hpp): [{ name, numbers: ['pitch', …] }].
    const tools = module.tool_conventions();
    this.tools = [];
    for (let i = 0; i < tools.size(); ++i) {
      const [name, numbers] = tools.get(i).split('|');
      this.tools.push({ name, numbers: numbers.split(' ') });
    }
    tools.delete();
  }

  // `orient convert --from FROM --to TO [--degrees] [--json] [--lock-degrees D]` over `lines`
  // (an array of strings, one rotation each): { status, out, err }.
  convert(from, to, lines, { degrees = false, json = false, lockDegrees = NaN } = {}) {
    return this.module.convert(from, to, lines.join('\n') + '\n', degrees, json, lockDegrees);
  }

  // `orient interpolate --method METHOD --from FROM --keys - --samples N [--degrees] [--json]
  // [--start-velocity S] [--end-velocity E] [--show-construction T]` with `keys` (text, one key
  // per line) as its standard input: { status, out, err }.
  interpolate(method, from, keys, samples, degrees = false, json = false, { startVelocity = '', endVelocity = '', construction = NaN } = {}) {
    return this.module.interpolate(method, from, keys, samples, degrees, json, startVelocity, endVelocity, construction);
  }

  // A key's rotation (its numbers as text, in representation `from`) turned by the shortest arc
  // from direction a to direction b: { status, out (the new numbers), err }.
  turnKey(from, values, a, b, { degrees = false } = {}) {
    return this.module.turn_key(from, degrees, values, ...a, ...b);
  }

  // A file in the module's memory (bytes: a Uint8Array), under a plain name: { status, err }.
  putFile(name, bytes) {
    return this.module.put_file(name, bytes);
  }

  // The bytes of a file the module wrote (a Uint8Array), removed from its memory.
  takeFile(name) {
    return this.module.take_file(name);
  }

  // `orient bvh info --json --lock-degrees D NAME`: { status, out, err }.
  bvhInfo(name, lockDegrees) {
    return this.module.bvh_info(name, lockDegrees);
  }

  // `orient bvh positions --all NAME`: { status, out, err }.
  bvhPositions(name) {
    return this.module.bvh_positions(name);
  }

  // `orient bvh to-gltf --force NAME OUTPUT`: { status, out, err }; takeFile(OUTPUT) has it.
  bvhToGltf(name, output) {
    return this.module.bvh_to_gltf(name, output);
  }

  // `orient ik two-bone --json` for three joints' positions and a target (each "x,y,z"; pole ''
  // for none): { status, out (the JSON), err }.
  ikTwoBone(root, mid, end, target, pole, soften, weight) {
    return this.module.ik_two_bone(root, mid, end, target, pole, soften, weight);
  }

  // `orient ik chain --solver SOLVER --offsets O --target T --limit …  --degrees --cones N --json`
  // (`limits` separated by '|'): { status, out, err }.
  ikChain(solver, offsets, target, limits, cones) {
    return this.module.ik_chain(solver, offsets, target, limits, cones);
  }

  // `orient bvh retarget --json --force SOURCE --onto TARGET OUTPUT` on files in memory:
  // { status, out (the report), err }; OUTPUT is then a file bvhPositions can read.
  bvhRetarget(source, onto, output) {
    return this.module.bvh_retarget(source, onto, output);
  }

  // A joint's rotation channels frame by frame, as the file has them (order '' and no filter)
  // or as `orient bvh convert --order JOINT=ORDER [--filter-euler]` writes them: { status, err,
  // order, names, degrees (Float64Array, frames × 3), near_lock, jumps (frame numbers) }.
  jointChannels(name, joint, order, filter, lockDegrees) {
    return this.module.joint_channels(name, joint, order, filter, lockDegrees);
  }

  // One rotation in many representations: the text tokens `orient convert` prints for each
  // (an object keyed by representation name), the conventions in gimbal lock, those within
  // `lockDegrees` of it, and each Euler output's distance from it (degrees). Throws an Error
  // with orient's message when the input is rejected.
  readouts(from, values, outputs, { degrees = false, lockDegrees = 10 } = {}) {
    const line = values.join(' ');
    const text = this.convert(from, outputs.map(o => o.name).join(','), [line], { degrees });
    if (text.status !== 0) throw new Error(text.err.trim());
    const tokens = text.out.trim().split(/\s+/);
    const result = { text: {}, locked: [], near: [], distance: {} };
    let at = 0;
    for (const o of outputs) {
      result.text[o.name] = tokens.slice(at, at + o.count);
      at += o.count;
    }
    // The lock flags come with the JSON form (`gimbal_lock_in`, `near_gimbal_lock_in`,
    // `lock_distance_degrees`), from the same conversion.
    const json = this.convert(from, outputs.map(o => o.name).join(','), [line], { degrees, json: true, lockDegrees });
    if (json.status === 0) {
      const j = JSON.parse(json.out);
      result.locked = j.gimbal_lock_in || [];
      result.near = j.near_gimbal_lock_in || [];
      result.distance = j.lock_distance_degrees || {};
    }
    return result;
  }

  // Unit quaternions [x, y, z, w] of several rotations given in one representation.
  quaternions(from, rows, { degrees = false } = {}) {
    return this.numbers(from, 'xyzw', rows, { degrees });
  }

  // Row-major matrices [9 numbers] of several rotations given in one representation.
  matrices(from, rows, { degrees = false } = {}) {
    return this.numbers(from, 'matrix', rows, { degrees });
  }

  // The numbers of several rotations (`rows`: arrays of numbers or of their text) in one output
  // representation. Throws an Error with orient's message when one is rejected.
  numbers(from, to, rows, { degrees = false } = {}) {
    const r = this.convert(from, to, rows.map(v => v.join(' ')), { degrees, json: true });
    if (r.status !== 0) throw new Error(r.err.trim());
    return r.out.trim().split('\n').map(l => JSON.parse(l)[to]);
  }
}

export async function loadOrient() {
  return new Orient(await createOrient());
}
