  // ---- part 7 of 9: the wave lab's time-averaged intensity (src/core/intensity.h) ----

  // World x (or z) of vertex `index` of a grid of `grid` vertices a side on a square of side
  // `size`: core/grid_coords.h vertexAt in doubles, -size/2 + index * size/(grid - 1). The
  // API's only copy of the rule (tests/web/one_source.test.mjs checks it against the core);
  // everything else reads the water through line(), which places points in the core.
  function vertexAt(index, grid, size) { return -size / 2 + index * (size / (grid - 1)); }
  class IntensityMethods {
    /**
     * Starts (again) the time-averaged intensity, the mean of h^2 per cell, over the steps
     * after {from} (a step now or later; default now). The view's intensity starts it too.
     */
    startIntensity(opts) {
      this._act('startIntensity', typeof opts === 'number' ? { from: opts } : actionValues(opts, 'startIntensity') || {});
      this._changed();
    }
    /**
     * The intensity now: {on, from, steps, field: grid * grid means of h^2 (m^2, row-major,
     * row = z) as a Float32Array (empty before startIntensity), lines: the view's
     * d sin(theta) = m lambda lines [{m, x0, z0, x1, z1}] (metres), reference: the mean the
     * view calls strong (a^2 / 2 of the strongest sine source)}.
     */
    intensity() {
      const r = this._live().intensity();
      return { on: r.on, from: r.from, steps: r.steps, field: Float32Array.from(r.field),
        lines: toArray(r.lines).map((l) => Object.assign({}, l)), reference: r.reference };
    }
    /** The mean of h^2 along a line, as line(spec) gives h[t]: {row}, {column} or {x0, z0, x1, z1, samples}. */
    intensityLine(spec) {
      const values = lineValues(spec, 'intensityLine');
      return lineResult(values, this._act('intensityLine', values).samples);
    }
    /** intensityLine(spec) as CSV text: distance_m, x_m, z_m, mean_h2_m2 (empty off the square). */
    intensityCSV(spec) {
      const values = lineValues(spec, 'intensityCSV'), samples = this.intensityLine(values);
      const { grid, size } = this.get(), rows = ['distance_m,x_m,z_m,mean_h2_m2'], v = (k) => vertexAt(k, grid, size);
      const at = (k) => {
        if ('row' in values) return [v(k), v(values.row)];
        if ('column' in values) return [v(values.column), v(k)];
        const u = samples.length > 1 ? k / (samples.length - 1) : 0;
        return [values.x0 + u * (values.x1 - values.x0), values.z0 + u * (values.z1 - values.z0)];
      };
      const [xs, zs] = at(0), fixed = (v) => String(Number(v.toFixed(6)));
      for (let k = 0; k < samples.length; ++k) {
        const [x, z] = at(k);
        rows.push([Math.hypot(x - xs, z - zs), x, z].map(fixed).join(',') + ',' + (Number.isFinite(samples[k]) ? String(samples[k]) : ''));
      }
      return rows.join('\n') + '\n';
    }
  }

