  // ---- the panel, the wave lab's intensity view (issue 22, item 4; panel.js opens this scope,
  // web/CMakeLists.txt joins the parts): a checkbox that colours the water by the mean of h^2
  // and draws the d sin(theta) = m lambda lines (p.view({intensity})), and a button that
  // restarts the averaging (p.startIntensity()) ----
  function intensityControls(panel) {
    const p = panel.playground;
    if (typeof p.intensity !== 'function') return [];
    const box = panel.checkbox('intensityView', Boolean(p.view().intensity), (on) => p.view({ intensity: on }));
    const restart = panel.button('intensityRestart', () => p.startIntensity(), { id: panel.id('intensity-restart') });
    return [box, panel.e('div', { class: 'buttons' }, [restart])];
  }

