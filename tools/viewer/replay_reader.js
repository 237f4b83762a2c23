// Reads an lwm replay file (docs/replay-format.md) from an ArrayBuffer into dense per-step arrays.
// Used by the viewer page (tools/viewer/viewer.js); plain JavaScript, no libraries.
"use strict";

function lwmDecodeReplay(buffer) {
  const bytes = new Uint8Array(buffer);
  const view = new DataView(buffer);
  const magic = String.fromCharCode(...bytes.subarray(0, 8));
  if (magic !== "LWMRPLY1") throw new Error("not an lwm replay file");
  let at = 8;
  const need = (n) => {
    if (at + n > bytes.length) throw new Error("the replay file is truncated");
  };
  need(4);
  const hlen = view.getUint32(at, true);
  at += 4;
  need(hlen);
  const header = JSON.parse(new TextDecoder().decode(bytes.subarray(at, at + hlen)));
  at += hlen;
  need(8);
  const frames = view.getUint32(at, true);
  const nbodies = view.getUint32(at + 4, true);
  at += 8;
  const ee = new Float32Array(frames * 3);
  const gripper = new Float32Array(frames);
  const reward = new Float32Array(frames);
  const poses = new Float32Array(frames * nbodies * 7);  // [step][body][x y z qx qy qz qw]
  const current = new Float32Array(nbodies * 7);
  for (let b = 0; b < nbodies; ++b) current[b * 7 + 6] = 1;
  for (let k = 0; k < frames; ++k) {
    need(22);
    for (let i = 0; i < 3; ++i) ee[k * 3 + i] = view.getFloat32(at + 4 * i, true);
    gripper[k] = view.getFloat32(at + 12, true);
    reward[k] = view.getFloat32(at + 16, true);
    const count = view.getUint16(at + 20, true);
    at += 22;
    need(count * 30);
    for (let c = 0; c < count; ++c) {
      const b = view.getUint16(at, true);
      if (b >= nbodies) throw new Error("replay names a body that is not in it");
      for (let i = 0; i < 7; ++i) current[b * 7 + i] = view.getFloat32(at + 2 + 4 * i, true);
      at += 30;
    }
    poses.set(current, k * nbodies * 7);
  }
  need(8);
  if (String.fromCharCode(...bytes.subarray(at, at + 8)) !== "LWMREND\n") throw new Error("the replay file is corrupt");
  return { header, frames, nbodies, ee, gripper, reward, poses };
}

if (typeof module !== "undefined") module.exports = { lwmDecodeReplay };
