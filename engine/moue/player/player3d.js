"use strict";
// moue view --3d (issue 35): moue's 3-D head (the GLB of `moue avatar`, embedded) drawn by three.js, driven
// each frame by the ARKit weights moue's mapping gives its FAPs, the head turned by FAPs 48-50 and the eyes
// by 23-26 (node rotations). The page's clock calls draw(frame); this script only draws.
(() => {
  const D3 = JSON.parse(document.getElementById("data3d").textContent);
  const bytesOf = (id) => {
    const bin = atob(document.getElementById(id).textContent);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  };
  async function gunzip(bytes) {
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
    return new Int16Array(await new Response(stream).arrayBuffer());
  }

  // -- the GLB: moue's own writer's subset (triangles, dense / sparse / zero accessors, node translations)
  function parseGLB(bytes) {
    const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    if (dv.getUint32(0, true) !== 0x46546C67) throw new Error("not a GLB");
    const n = dv.getUint32(12, true);
    const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + n)));
    const m = dv.getUint32(20 + n, true);
    return { json, bin: bytes.slice(28 + n, 28 + n + m) };
  }
  const TYPES = { 5126: Float32Array, 5125: Uint32Array, 5123: Uint16Array, 5121: Uint8Array };
  const COMPS = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };
  function view(g, v, T, count, offset) {
    const bv = g.json.bufferViews[v];
    const start = bv.byteOffset + (offset || 0);
    return new T(g.bin.buffer.slice(start, start + count * T.BYTES_PER_ELEMENT));
  }
  function accessor(g, i) {
    const a = g.json.accessors[i], c = COMPS[a.type], T = TYPES[a.componentType];
    let out = a.bufferView === undefined ? new T(a.count * c) : view(g, a.bufferView, T, a.count * c, a.byteOffset);
    if (a.sparse) {
      const idx = view(g, a.sparse.indices.bufferView, TYPES[a.sparse.indices.componentType], a.sparse.count);
      const val = view(g, a.sparse.values.bufferView, T, a.sparse.count * c);
      for (let k = 0; k < a.sparse.count; k++) out.set(val.subarray(k * c, k * c + c), idx[k] * c);
    }
    if (a.normalized) out = Float32Array.from(out, (x) => x / 255);
    return { array: out, size: c };
  }
  function sparse(d) {
    const idx = [];
    for (let v = 0; v < d.length / 3; v++) if (d[3 * v] || d[3 * v + 1] || d[3 * v + 2]) idx.push(v);
    const val = new Float32Array(idx.length * 3);
    idx.forEach((v, i) => { val[3 * i] = d[3 * v]; val[3 * i + 1] = d[3 * v + 1]; val[3 * i + 2] = d[3 * v + 2]; });
    return { idx: Uint32Array.from(idx), val };
  }
  function blend(m) {
    const attr = m.geometry.attributes.position, out = attr.array, infl = m.morphTargetInfluences;
    out.set(m.userData.base);
    let moved = false;
    for (let k = 0; k < infl.length; k++) {
      const w = infl[k];
      if (!w) continue;
      const { idx, val } = m.userData.deltas[k];
      for (let i = 0; i < idx.length; i++) {
        const o = 3 * idx[i];
        out[o] += w * val[3 * i]; out[o + 1] += w * val[3 * i + 1]; out[o + 2] += w * val[3 * i + 2];
      }
      moved = moved || idx.length > 0;
    }
    attr.needsUpdate = true;
    if (m.userData.smooth && (moved || m.userData.moved)) m.geometry.computeVertexNormals();
    m.userData.moved = moved;
  }
  function build(g) {
    const mats = g.json.materials.map((m) => {
      const p = m.pbrMetallicRoughness, col = p.baseColorFactor;
      // Lambert shading: a software WebGL (SwiftShader) draws it fast enough for 25 fps; the GLB's PBR
      // factors are for the other players
      return new THREE.MeshLambertMaterial({ color: new THREE.Color(col[0], col[1], col[2]),
        side: m.doubleSided ? THREE.DoubleSide : THREE.FrontSide });
    });
    const nodes = g.json.nodes.map((n) => {
      const o = new THREE.Group();
      o.name = n.name;
      if (n.translation) o.position.fromArray(n.translation);
      if (n.mesh !== undefined) {
        const mesh = g.json.meshes[n.mesh], names = mesh.extras.targetNames;
        for (const p of mesh.primitives) {
          const geo = new THREE.BufferGeometry();
          const pos = accessor(g, p.attributes.POSITION), nor = accessor(g, p.attributes.NORMAL);
          geo.setAttribute("position", new THREE.BufferAttribute(pos.array, 3));
          geo.setAttribute("normal", new THREE.BufferAttribute(nor.array, 3));
          let mat = mats[p.material];
          if (p.attributes.COLOR_0 !== undefined) {
            const c = accessor(g, p.attributes.COLOR_0), rgb = new Float32Array(pos.array.length);
            for (let v = 0; v < pos.array.length / 3; v++) for (let k = 0; k < 3; k++) rgb[3 * v + k] = c.array[c.size * v + k];
            geo.setAttribute("color", new THREE.BufferAttribute(rgb, 3));
            mat = mat.clone(); mat.vertexColors = true;
          }
          geo.setIndex(new THREE.BufferAttribute(accessor(g, p.indices).array, 1));
          // the targets are blended here, on the CPU, a few sparse ones a frame: a software WebGL
          // (SwiftShader) then draws a plain mesh (morph targets in its vertex shader cost 20 ms a frame)
          const obj = new THREE.Mesh(geo, mat);
          obj.morphTargetDictionary = Object.fromEntries(names.map((x, k) => [x, k]));
          obj.morphTargetInfluences = new Array(names.length).fill(0);
          obj.userData.base = pos.array.slice();
          obj.userData.deltas = p.targets.map((t) => sparse(accessor(g, t.POSITION).array));
          obj.userData.smooth = p.attributes.COLOR_0 !== undefined;      // the skin: its normals follow it
          obj.frustumCulled = false;
          o.add(obj);
          meshes.push(obj);
        }
      }
      return o;
    });
    g.json.nodes.forEach((n, i) => (n.children || []).forEach((c) => nodes[i].add(nodes[c])));
    for (const i of g.json.scenes[0].nodes) scene.add(nodes[i]);
    return Object.fromEntries(nodes.map((o) => [o.name, o]));
  }

  const meshes = [];
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xeceef2);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
  const key = new THREE.DirectionalLight(0xffffff, 2.2); key.position.set(0.35, 0.5, 1.0); scene.add(key);
  const fill = new THREE.DirectionalLight(0xffffff, 0.6); fill.position.set(-0.6, 0.1, 0.6); scene.add(fill);
  const canvas = document.createElement("canvas");
  canvas.id = "face3d";
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  // a software WebGL (SwiftShader: no GPU, as in headless Chromium) draws at 0.6 of the page's pixels,
  // scaled up by the browser, to keep 25 frames a second
  const SOFTWARE = (() => {
    const gl = renderer.getContext(), info = gl.getExtension("WEBGL_debug_renderer_info");
    return /swiftshader|llvmpipe|software/i.test(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : "");
  })();
  const camera = new THREE.PerspectiveCamera(22, 1, 0.05, 5);      // the head and a little neck, 0.78 m away
  const VIEWS = { front: 0, "three-quarter": 35, side: 80 };
  let nodes = null, W = null, R = null, angle = 0;
  const N = D3.names.length, F = D3.frames;

  function aim() {
    const a = angle * Math.PI / 180, d = 0.78, y = D3.look_at[1];
    camera.position.set(D3.look_at[0] + d * Math.sin(a), y + 0.01, D3.look_at[2] + d * Math.cos(a));
    camera.lookAt(D3.look_at[0], y, D3.look_at[2]);
  }
  const V = window.moue3d = {
    on: true, view: "front", drawn: 0, maxDrawMs: 0,
    ready: (async () => {
      nodes = build(parseGLB(bytesOf("glb")));
      const all = await gunzip(bytesOf("frames3d"));
      W = all.subarray(0, F * N); R = all.subarray(F * N, F * N + F * 9);
      V.targets = meshes.map((m) => Object.keys(m.morphTargetDictionary).length);
      aim();
      renderer.compile(scene, camera);          // the shaders now, not in the first played frame
    })(),
    canvas, software: SOFTWARE,
    project(x, y, z) {        // a point of the head's frame (metres, the head turned as drawn) -> canvas pixels
      const v = new THREE.Vector3(x, y, z);
      nodes.Head.updateWorldMatrix(true, false);
      v.sub(nodes.Head.position).applyQuaternion(nodes.Head.quaternion).add(nodes.Head.position).project(camera);
      return [(v.x + 1) / 2 * canvas.clientWidth, (1 - v.y) / 2 * canvas.clientHeight];
    },
    setView(name) { angle = VIEWS[name] ?? 0; V.view = name; aim(); },
    resize(w, h, dpr) {
      renderer.setPixelRatio(dpr * (SOFTWARE ? 0.6 : 1)); renderer.setSize(w, h, true);
      camera.aspect = w / h; camera.updateProjectionMatrix();
    },
    draw(f) {
      const t0 = performance.now();
      f = Math.max(0, Math.min(F - 1, f));
      for (const m of meshes) {
        const infl = m.morphTargetInfluences, dict = m.morphTargetDictionary;
        for (let k = 0; k < N; k++) infl[dict[D3.names[k]]] = W[f * N + k] / D3.weight_scale;
        blend(m);
      }
      const r = (k) => R[f * 9 + k] / D3.angle_scale;
      // MPEG-4 signs (moue.targets.compute.rotations): yaw + = to the face's left (about +y), pitch + = down
      // (about +x), roll + = to its right (about +z); the head turns about the neck (the Head node's origin)
      nodes.Head.rotation.set(r(1), r(0), r(2), "YXZ");
      nodes.LeftEye.rotation.set(r(4), r(3), 0, "YXZ");
      nodes.RightEye.rotation.set(r(7), r(6), 0, "YXZ");
      renderer.render(scene, camera);
      const ms = performance.now() - t0; V.drawn++; if (ms > V.maxDrawMs) V.maxDrawMs = ms;
    },
  };
})();
