// lightc's WebGL2 runner: draws the jobs in the page's `jobs` element
// (written by runtime/src/webgl/page.rs) and writes the read-back pixels
// into the `result` element, which `chromium --dump-dom` prints.
//
// Result lines: `context VERSION on RENDERER`, then per job `job K ok`
// followed by one `pass BASE64` per pass (the RGBA32F pixels as
// glReadPixels returns them, bottom row first), or `job K error MESSAGE`;
// last `done`. Anything else on the first line is a setup error.
"use strict";
(function () {
  const result = document.getElementById("result");
  const input = document.getElementById("jobs");
  const spec = JSON.parse(input.textContent);
  // The input is not needed in the dumped page.
  input.remove();
  const lines = [];
  const canvas = document.createElement("canvas");
  const gl = canvas.getContext("webgl2", { antialias: false, depth: false, stencil: false });
  if (!gl) {
    result.textContent = "error: no WebGL2 context";
    return;
  }
  if (!gl.getExtension("EXT_color_buffer_float")) {
    result.textContent = "error: WebGL2 without EXT_color_buffer_float, which an RGBA32F render target needs";
    return;
  }
  const debug = gl.getExtension("WEBGL_debug_renderer_info");
  const renderer = debug ? gl.getParameter(debug.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  lines.push("context " + gl.getParameter(gl.VERSION) + " on " + renderer);
  const alignment = gl.getParameter(gl.UNIFORM_BUFFER_OFFSET_ALIGNMENT);

  function decode(text) {
    const s = atob(text);
    const bytes = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
    return bytes;
  }

  function encode(bytes) {
    let s = "";
    for (let i = 0; i < bytes.length; i += 0x8000) {
      s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    }
    return btoa(s);
  }

  function check(doing) {
    const code = gl.getError();
    if (code !== gl.NO_ERROR) throw new Error(doing + ": GL error 0x" + code.toString(16));
  }

  function shader(type, source, stage, made) {
    const s = gl.createShader(type);
    made.shaders.push(s);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) {
      throw new Error("the " + stage + " does not compile: " + gl.getShaderInfoLog(s));
    }
    return s;
  }

  function program(pair, textures, made) {
    const p = gl.createProgram();
    made.programs.push(p);
    gl.attachShader(p, shader(gl.VERTEX_SHADER, pair.vertex, "vertex stage", made));
    gl.attachShader(p, shader(gl.FRAGMENT_SHADER, pair.fragment, "fragment stage", made));
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) {
      throw new Error("the program does not link: " + gl.getProgramInfoLog(p));
    }
    const blocks = gl.getProgramParameter(p, gl.ACTIVE_UNIFORM_BLOCKS);
    for (let b = 0; b < blocks; b++) gl.uniformBlockBinding(p, b, spec.uniform_binding);
    gl.useProgram(p);
    textures.forEach(function (t, unit) {
      t.names.forEach(function (name) {
        const location = gl.getUniformLocation(p, name);
        if (location) gl.uniform1i(location, unit);
      });
    });
    check("linking the program and binding its uniforms");
    return p;
  }

  function upload(textures, made) {
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    textures.forEach(function (t, unit) {
      const name = gl.createTexture();
      made.textures.push(name);
      gl.activeTexture(gl.TEXTURE0 + unit);
      const target = t.cube ? gl.TEXTURE_CUBE_MAP : gl.TEXTURE_2D;
      gl.bindTexture(target, name);
      t.levels.forEach(function (l, level) {
        l.layers.forEach(function (layer, face) {
          const bytes = decode(layer);
          let data;
          if (t.component === gl.FLOAT) data = new Float32Array(bytes.buffer);
          else if (t.component === gl.HALF_FLOAT) data = new Uint16Array(bytes.buffer);
          else data = bytes;
          const at = t.cube ? gl.TEXTURE_CUBE_MAP_POSITIVE_X + face : gl.TEXTURE_2D;
          gl.texImage2D(at, level, t.internal_format, l.width, l.height, 0, gl.RGBA,
            t.component, data);
        });
      });
      t.parameters.forEach(function (p) { gl.texParameteri(target, p[0], p[1]); });
      gl.texParameteri(target, gl.TEXTURE_BASE_LEVEL, 0);
      gl.texParameteri(target, gl.TEXTURE_MAX_LEVEL, t.levels.length - 1);
      gl.texParameterf(target, gl.TEXTURE_MIN_LOD, 0);
      gl.texParameterf(target, gl.TEXTURE_MAX_LOD, t.max_lod);
    });
    check("uploading the textures");
  }

  function target(width, height, made) {
    const framebuffer = gl.createFramebuffer();
    made.framebuffers.push(framebuffer);
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    [[gl.RGBA32F, gl.COLOR_ATTACHMENT0], [gl.DEPTH_COMPONENT24, gl.DEPTH_ATTACHMENT]].forEach(function (a) {
      const renderbuffer = gl.createRenderbuffer();
      made.renderbuffers.push(renderbuffer);
      gl.bindRenderbuffer(gl.RENDERBUFFER, renderbuffer);
      gl.renderbufferStorage(gl.RENDERBUFFER, a[0], width, height);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, a[1], gl.RENDERBUFFER, renderbuffer);
    });
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE) {
      throw new Error("the RGBA32F + DEPTH_COMPONENT24 framebuffer is incomplete: 0x" + status.toString(16));
    }
  }

  function attributes(vertices, surfaces, made) {
    const array = gl.createVertexArray();
    made.arrays.push(array);
    gl.bindVertexArray(array);
    const buffers = [[vertices, [[spec.locations.position, 3, 0], [spec.locations.normal, 3, 12]]]];
    if (surfaces.length > 0) {
      buffers.push([surfaces, [[spec.locations.texcoord, 2, 0], [spec.locations.tangent, 4, 8]]]);
    }
    buffers.forEach(function (b) {
      const buffer = gl.createBuffer();
      made.buffers.push(buffer);
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, decode(b[0]), gl.STATIC_DRAW);
      b[1].forEach(function (a) {
        gl.enableVertexAttribArray(a[0]);
        gl.vertexAttribPointer(a[0], a[1], gl.FLOAT, false, 24, a[2]);
      });
    });
  }

  function pass(p, pass, made) {
    target(pass.width, pass.height, made);
    attributes(pass.vertices, pass.surfaces, made);
    gl.useProgram(p);
    gl.viewport(0, 0, pass.width, pass.height);
    gl.disable(gl.BLEND);
    gl.disable(gl.SCISSOR_TEST);
    if (pass.cull_back) {
      gl.enable(gl.CULL_FACE);
      gl.cullFace(gl.BACK);
      gl.frontFace(gl.CCW);
    } else {
      gl.disable(gl.CULL_FACE);
    }
    gl.enable(gl.DEPTH_TEST);
    gl.depthMask(true);
    gl.depthFunc(pass.depth[0] === "less" ? gl.LESS : gl.GREATER);
    gl.clearBufferfv(gl.COLOR, 0, spec.clear);
    gl.clearBufferfv(gl.DEPTH, 0, [pass.depth[1]]);
    check("clearing the target");
    const block = pass.block;
    const stride = Math.ceil(block / alignment) * alignment;
    const given = decode(pass.uniforms);
    const bytes = new Uint8Array(Math.max(1, pass.ranges.length) * stride);
    for (let i = 0; i < pass.ranges.length; i++) {
      bytes.set(given.subarray(i * block, (i + 1) * block), i * stride);
    }
    const ubo = gl.createBuffer();
    made.buffers.push(ubo);
    gl.bindBuffer(gl.UNIFORM_BUFFER, ubo);
    gl.bufferData(gl.UNIFORM_BUFFER, bytes, gl.STATIC_DRAW);
    const mode = pass.topology === "points" ? gl.POINTS : gl.TRIANGLES;
    pass.ranges.forEach(function (r, i) {
      if (r[1] <= r[0]) return;
      gl.bindBufferRange(gl.UNIFORM_BUFFER, spec.uniform_binding, ubo, i * stride, block);
      gl.drawArrays(mode, r[0], r[1] - r[0]);
    });
    check("drawing");
    const pixels = new Float32Array(pass.width * pass.height * 4);
    gl.readPixels(0, 0, pass.width, pass.height, gl.RGBA, gl.FLOAT, pixels);
    check("reading the target back");
    return encode(new Uint8Array(pixels.buffer));
  }

  function release(made) {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.bindVertexArray(null);
    gl.useProgram(null);
    made.programs.forEach(function (x) { gl.deleteProgram(x); });
    made.shaders.forEach(function (x) { gl.deleteShader(x); });
    made.buffers.forEach(function (x) { gl.deleteBuffer(x); });
    made.textures.forEach(function (x) { gl.deleteTexture(x); });
    made.arrays.forEach(function (x) { gl.deleteVertexArray(x); });
    made.framebuffers.forEach(function (x) { gl.deleteFramebuffer(x); });
    made.renderbuffers.forEach(function (x) { gl.deleteRenderbuffer(x); });
  }

  spec.jobs.forEach(function (job, k) {
    const made = { programs: [], shaders: [], buffers: [], textures: [], arrays: [], framebuffers: [], renderbuffers: [] };
    try {
      const points = program(job.points, job.textures, made);
      const triangles = program(job.triangles, job.textures, made);
      upload(job.textures, made);
      const passes = job.passes.map(function (p) {
        return "pass " + pass(p.topology === "points" ? points : triangles, p, made);
      });
      lines.push("job " + k + " ok");
      passes.forEach(function (line) { lines.push(line); });
    } catch (e) {
      lines.push("job " + k + " error " + String(e && e.message ? e.message : e).replace(/\s+/g, " "));
    }
    release(made);
  });
  lines.push("done");
  result.textContent = lines.join("\n");
})();
