  // ---- part 8 of 9: loadMesh off the page's thread (issue 24 item 4) ----
  // A mesh is imported, welded and fitted (src/core/custom_object.h makeCustomObject: seconds
  // for a few hundred thousand triangles) in a Web Worker that runs its own instance of the
  // core: this copy of sumyeon-wasm.js, its factory's source as a blob: URL (no network, so
  // file:// pages and the offline file too) and the module this page already compiled,
  // posted to it. It posts back the object as flat arrays; the page's core adopts it
  // (adoptMesh) without computing it again, and the worker is ended, its memory with it.
  // Where no worker can be made (a policy without worker-src blob:, no Worker, the page's
  // switch __sumyeonNoMeshWorker = true) or it fails to start, the core parses the file on
  // the page as before: the same object, the same messages.
  const meshWorkerUrls = registry.meshWorkerUrls || (registry.meshWorkerUrls = new WeakMap());

  // The worker's own code (runs there, after the factory's source): one request, one answer.
  // {failed}: it could not start (the page parses instead); {error}: the core's refusal, or
  // the core stopped on this file (not tried again on the page, where it would stop the same).
  function meshWorkerMain() {
    var fail = function (e) { self.postMessage({ failed: String(e && e.message || e) }); };
    self.onmessageerror = fail;
    self.onmessage = function (event) {
      var d = event.data;
      SumyeonWasm({ instantiateWasm: function (imports, receive) {
        WebAssembly.instantiate(d.module, imports).then(function (instance) { receive(instance, d.module); }, fail);
        return {};
      } }).then(function (core) {
        var r;
        try {
          r = core.parseMesh(d.values, d.bytes);
        } catch (e) {
          self.postMessage({ error: 'mesh: the core stopped while reading the file (' + String(e && e.message || e) + ')' });
          return;
        }
        if (r.error) { self.postMessage({ error: r.error }); return; }
        self.postMessage(r, [r.positions.buffer, r.normals.buffer, r.indices.buffer, r.spheres.buffer]);
      }, fail);
    };
  }

  // A new worker, or null where none can be made here.
  function newMeshWorker(factory) {
    if (registry.meshWorkerRefused || global.__sumyeonNoMeshWorker === true) return null;
    if (typeof factory !== 'function' || typeof Worker !== 'function' || typeof Blob !== 'function' ||
        !global.URL || typeof URL.createObjectURL !== 'function') return null;
    try {
      let url = meshWorkerUrls.get(factory);
      if (!url) {
        // NOTE: the factory runs in the worker as emitted for the page (-sENVIRONMENT=web):
        // its startup lists document and window, absent in a worker; 0 stands for them
        // there (the worker's core has no canvas and draws nothing).
        const source = 'var _scriptDir, document = 0, window = 0;\nvar SumyeonWasm = (' + factory.toString() + ');\n(' +
          meshWorkerMain.toString() + ')();\n';
        url = URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
        meshWorkerUrls.set(factory, url);
      }
      return new Worker(url);
    } catch (e) {
      registry.meshWorkerRefused = true;  // a policy refused it: asked once a page, not every file
      return null;
    }
  }

  // The worker's answer: {error} (the core's refusal), the flat object, or null (no worker
  // could do it: the caller parses on the page).
  async function parseInWorker(values, bytes) {
    const factory = global.SumyeonWasm, compiledModule = compiled.get(factory);
    if (!compiledModule) return null;
    const module = await compiledModule;
    const worker = newMeshWorker(factory);
    if (!worker) return null;
    return new Promise((resolve) => {
      const done = (result, started) => {
        worker.terminate();
        if (!started) registry.meshWorkerRefused = true;
        resolve(result);
      };
      worker.onmessage = (event) => {
        const d = event.data;
        done(d && !d.failed ? d : null, d && !d.failed);
      };
      worker.onerror = (event) => { event.preventDefault(); done(null, false); };
      worker.onmessageerror = () => done(null, false);
      try {
        const copy = bytes.slice();  // the caller's buffer stays whole and theirs
        worker.postMessage({ module, values, bytes: copy }, [copy.buffer]);
      } catch (e) {
        worker.terminate();
        resolve(null);  // a value that cannot be posted: the core on the page words the message
      }
    });
  }

  class MeshWorkerMethods {
    // loadMesh's last step: the file into the core, in a worker where one can be made.
    async _meshIntoCore(values, bytes) {
      const r = await parseInWorker(values, bytes);
      const core = this._live();
      if (!r) {
        this._act('loadMesh', values, bytes);
      } else {
        const error = r.error || core.adoptMesh(r);
        if (error) throw new RangeError(error);
      }
      return core.lastMesh();
    }
  }
