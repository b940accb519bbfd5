  // ---- part 6 of 9: probes, the wave meter's data (src/core/probes.h) ----
  // A probe records the water's height at its point after every step (the cpu backend: in the
  // step itself; the gpu backend: gathered every step on the GPU and read back behind a fence
  // once a frame, so its newest samples come a frame or two late). The recording keeps the
  // last 4096 steps (kProbeWindow); reset() empties it (time starts again at 0) and keeps the
  // probes; clearLab() leaves them; a setup's probes replace them when it opens.
  // A CSV number: the float's own decimal (Number → shortest round trip), '' for none.
  const csvNumber = (v) => (Number.isFinite(v) ? String(v) : '');
  class ProbeMethods {
    /** A probe at {x, z} (metres on the water): its id. At most 8 at once (kMaxProbes). */
    probe(opts) { return this._act('probe', actionValues(opts, 'probe')).id; }
    /** Removes the probe with this id (or {id}). */
    removeProbe(id) { this._act('removeProbe', id !== null && typeof id === 'object' ? actionValues(id, 'removeProbe') : { id }); }
    /** Removes every probe. */
    clearProbes() { this._act('clearProbes', {}); }
    /** The probes: [{id, x, z, h}], h the newest recorded height (m; NaN before the first step). */
    probes() { return toArray(this._live().probes()).map((p) => ({ id: p.id, x: p.x, z: p.z, h: p.h })); }
    /**
     * The recording of the last steps (at most 4096): {t: Float64Array of
     * simulated seconds (step x dt), series: [{id, x, z, h: Float32Array}]}, oldest first; h is
     * NaN where the probe was not yet placed.
     */
    probeSeries() {
      const s = this._live().probeSeries();
      return { t: s.t, series: toArray(s.series).map((p) => ({ id: p.id, x: p.x, z: p.z, h: p.h })) };
    }
    /** probeSeries() as CSV text: a header t,probe_<id>_x<x>_z<z>,... then a row a step (s, m). */
    probeCSV() {
      const { t, series } = this.probeSeries();
      const lines = [['t', ...series.map((p) => 'probe_' + p.id + '_x' + p.x + '_z' + p.z)].join(',')];
      for (let i = 0; i < t.length; ++i) lines.push([csvNumber(t[i]), ...series.map((p) => csvNumber(p.h[i]))].join(','));
      return lines.join('\n') + '\n';
    }
  }
