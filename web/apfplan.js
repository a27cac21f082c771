// The apfplan core in the browser: hand-written glue for crates/apfplan-wasm's C ABI.
//
// Each request is UTF-8 JSON written into memory the module allocated (apf_alloc), the
// function returns 0 (ok) or 1 (error) and leaves its JSON answer at apf_out_ptr() /
// apf_out_len(). apf_field also leaves 3·nx·ny f64 (potential, force x, force y) at
// apf_field_ptr(). The module imports nothing.

const enc = new TextEncoder();
const dec = new TextDecoder();

/** A scenario, planner or request error, with the core's one-line message. */
export class ApfError extends Error {
  constructor(message) {
    super(message);
    this.name = "ApfError";
  }
}

export class Apf {
  /** Fetch, compile and instantiate `url` (default: apfplan.wasm beside this module). */
  static async load(url = new URL("./apfplan.wasm", import.meta.url)) {
    const resp = await fetch(url);
    if (!resp.ok) throw new Error(`cannot load ${url}: HTTP ${resp.status} (run \`make wasm\`)`);
    let module;
    if (WebAssembly.compileStreaming && (resp.headers.get("content-type") || "").startsWith("application/wasm")) {
      module = await WebAssembly.compileStreaming(resp);
    } else {
      module = await WebAssembly.compile(await resp.arrayBuffer());
    }
    return new Apf(module);
  }

  constructor(module) {
    this.module = module;
    this.lastLoad = null;
    this.files = new Map(); // map files given to the module (path → Uint8Array), kept across a restart
    this._instantiate();
  }

  _instantiate() {
    this.instance = new WebAssembly.Instance(this.module, {});
    this.x = this.instance.exports;
    for (const [path, bytes] of this.files) this._call("apf_file", { path, bytes: Array.from(bytes) });
  }

  /** Give the module a file that scenarios' `map: {file: ...}` sections name (a ROS map YAML,
   * its image, a MovingAI `.map`), by the path the scenario uses. */
  addFile(path, bytes) {
    this._call("apf_file", { path, bytes: Array.from(bytes) });
    this.files.set(path, bytes);
  }

  /** Load `text` as `loadScenario` does, first fetching (relative to the URL `base`) the map
   * files it asks for that the module does not have yet — the map YAML, then its image. */
  async loadScenarioFetching(text, base, settings = []) {
    for (;;) {
      try {
        return this.loadScenario(text, settings);
      } catch (e) {
        const need = e instanceof ApfError ? this._call("apf_missing").filter((p) => !this.files.has(p)) : [];
        if (!need.length) throw e;
        for (const p of need) {
          const url = new URL(p, base);
          const r = await fetch(url);
          if (!r.ok) throw new ApfError(`${p}: cannot fetch ${url}: HTTP ${r.status} (run \`make wasm\`, which copies the maps to web/maps/)`);
          this.addFile(p, new Uint8Array(await r.arrayBuffer()));
        }
      }
    }
  }

  _call(name, request) {
    const bytes = enc.encode(request === undefined ? "" : JSON.stringify(request));
    let code;
    try {
      const ptr = this.x.apf_alloc(bytes.length);
      new Uint8Array(this.x.memory.buffer, ptr, bytes.length).set(bytes);
      code = this.x[name](ptr, bytes.length);
      this.x.apf_free(ptr, bytes.length);
    } catch (e) {
      // A trap (a panic in the core aborts): start a fresh instance with the last scene.
      this._instantiate();
      if (this.lastLoad && name !== "apf_load") this._call("apf_load", this.lastLoad);
      throw new ApfError(`internal error in ${name}: ${e.message}`);
    }
    const out = new Uint8Array(this.x.memory.buffer, this.x.apf_out_ptr(), this.x.apf_out_len());
    const answer = JSON.parse(dec.decode(out));
    if (code !== 0) throw new ApfError(answer.error);
    return answer;
  }

  /** Presets (name, summary), statuses, escape kinds, bundled scene names. */
  catalog() {
    return this._call("apf_catalog");
  }

  /** The YAML text of a bundled scene. */
  scene(name) {
    return this._call("apf_scene", { name }).text;
  }

  /** A bundled scene: {name, dir, text}; `dir` is the folder (relative to the page) of its map
   * files, "" for a scene without them. */
  sceneInfo(name) {
    return this._call("apf_scene", { name });
  }

  /** Parse and validate YAML/JSON text (and `key.path=value` settings); it becomes the
   * current scenario. Returns {spec, bounds, start, goal, radius, time_step, moving, shapes, map}. */
  loadScenario(text, settings = []) {
    const req = { text, settings };
    const d = this._call("apf_load", req);
    this.lastLoad = req;
    return d;
  }

  /** Plan the current scenario: {planner, status, steps, path_length, min_clearance, path,
   * escapes, collision, guide, params, ...}. */
  plan(preset = null, overrides = null) {
    return this._call("apf_plan", { preset, overrides });
  }

  /** The resolved parameters of a preset with overrides. */
  params(preset = null, overrides = null) {
    return this._call("apf_params", { preset, overrides });
  }

  /** Seconds per plan, measured here over `repeat` plans without any output. */
  timePlan(preset = null, overrides = null, repeat = 1) {
    const t0 = performance.now();
    this._call("apf_time_plan", { preset, overrides, repeat });
    return (performance.now() - t0) / 1000 / repeat;
  }

  /** The obstacles' shapes at time t. */
  shapes(t = 0) {
    return this._call("apf_shapes", { t });
  }

  /** Potential and force on an nx × ny grid over the workspace at time t:
   * {nx, ny, lo, hi, potential_min, potential_max, data: Float64Array(3·nx·ny)} (a copy). */
  field(nx, ny, t = 0, preset = null, overrides = null) {
    const h = this._call("apf_field", { nx, ny, t, preset, overrides });
    h.data = new Float64Array(this.x.memory.buffer, this.x.apf_field_ptr(), 3 * nx * ny).slice();
    return h;
  }

  /** YAML of `spec` (a scenario as JSON) through the core's writer (same schema). */
  toYaml(spec) {
    return this._call("apf_to_yaml", { text: JSON.stringify(spec) }).yaml;
  }
}
