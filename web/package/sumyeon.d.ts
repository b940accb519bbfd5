// Sumyeon's JavaScript API as TypeScript declarations: the classic scripts' globals
// (sumyeon-wasm.js, sumyeon.js: window.Sumyeon; panel.js: SumyeonPanel; dispersion.js:
// SumyeonDispersion; section_plot.js: SumyeonSection; the auto-mount script's SumyeonAuto
// and its opt-out) and the iframe player's postMessage protocol,
// version 1 (Sumyeon.Embed). The ES module (sumyeon.mjs) has its own sumyeon.d.mts, which
// refers to these. web/README.md describes every call; the package's browser test
// (tests/web/package.test.mjs) checks that every public method of a live playground and every
// parameter of the core's table is declared here.
//
// A page of classic scripts: `/// <reference types="sumyeon/classic" />`.

declare namespace Sumyeon {
  /** The core's parameters by their API names (src/core/README.md, Parameters). */
  interface Params {
    /** height-field vertices per side (N x N), an integer in [8, 4096] */
    grid: number;
    /** side of the water square, metres, [1, 1000] */
    size: number;
    /** fixed simulation step, seconds, [0.0001, 0.1] */
    dt: number;
    /** the paper's Dp, the wave lifetime, [0, 1] */
    dp: number;
    /** the 3x3 filter C(i,j) */
    kernel: 4 | 8 | 'iso' | 'custom' | 'iwave';
    /** kernel iso: the long-wave speed c, cells a step, [0.01, 1] */
    isoSpeed: number;
    /** kernel iwave: the gain beta, [0.01, 2] */
    iwaveGain: number;
    /** kernel custom: C(-1,-1) .. C(1,1), each in [-4, 4] */
    w00: number; w01: number; w02: number;
    w10: number; w11: number; w12: number;
    w20: number; w21: number; w22: number;
    /** yes: run a filter the stability check refuses */
    allowUnstable: 'no' | 'yes';
    boundary: 'reflect' | 'absorb';
    /** width of the absorbing band, cells, [1, 256] */
    sponge: number;
    /** the paper's AF, the acceleration factor of equation (3), [-1, 1] */
    af: number;
    afMode: 'fixed' | 'physical';
    /** physical AF = afCoeff * ln(mass * speed / afRef), [0, 1] */
    afCoeff: number;
    /** kg m/s, [1, 1000000] */
    afRef: number;
    /** equation (3)'s form (offset: the rejected first form) */
    afForm: 'offset' | 'push' | 'body' | 'share';
    /** the sphere footprint's smooth edge, cells, [0, 4] */
    softness: number;
    volume: 'keep' | 'free';
    /** cannon launch angle, degrees, [0, 89] */
    elevation: number;
    /** cannon steering angle from +z toward +x, degrees, [-80, 80] */
    azimuth: number;
    /** launch impulse J, N s, [10, 5000] */
    force: number;
    /** shell radius, metres, [0.05, 1] */
    radius: number;
    /** shell density, kg/m^3, [1100, 20000] */
    density: number;
    material: 'custom' | 'brick' | 'stone' | 'iron' | 'steel' | 'lead';
    /** m/s, [0.5, 15] */
    fishSpeed: number;
    /** degrees, [10, 85] */
    fishAngle: number;
    fishSpheres: 'paper' | 'fit3' | 'fit8' | 'fit16';
    /** most steps for one displayed frame, [1, 64] */
    stepsPerFrame: number;
    backend: 'auto' | 'gpu' | 'cpu';
    /** drawing buffer as a share of devicePixelRatio, [0, 1]; 0 adapts it */
    resolution: number;
    caustics: 'off' | 'on';
    underwater: 'off' | 'on';
    snapshot: 'auto' | 'read' | 'mirror';
    floatCoupling: 'pressure' | 'imprint';
  }
  /** What get() returns: every parameter, and the custom filter's nine weights as one list. */
  interface ParamValues extends Params {
    weights: number[];
  }
  /** What set() and create() take: any of the parameters, and `weights` (nine numbers, row-major). */
  type ParamInput = Partial<Params> & { weights?: readonly number[] };

  interface ViewOptions {
    /** draw the bodies' bounding spheres (the paper's Figure 9 view) */
    spheres?: boolean;
    /** draw the predicted trajectory */
    trajectory?: boolean;
    /** the drawn water heights and slopes times 1..10 (default 1) */
    exaggeration?: number;
    /** the water coloured by the mean of h^2 (bright = strong) and the d sin(theta) = m lambda lines; starts the mean if it had not */
    intensity?: boolean;
  }
  interface CameraInput {
    /** degrees */
    yaw?: number;
    /** degrees */
    pitch?: number;
    /** metres */
    distance?: number;
  }
  interface Camera {
    yaw: number;
    pitch: number;
    distance: number;
    /** where the eye is, metres */
    eye: [number, number, number];
    /** the point it turns around, metres */
    target: [number, number, number];
  }

  /** Sumyeon.create's options: page options, and any parameter by its name. */
  interface CreateOptions extends ParamInput {
    /** parameters as one object (the same as giving them at the top level) */
    params?: ParamInput;
    /** a URL query (location.search): its parameters are lenient, see Playground.messages */
    query?: string;
    view?: ViewOptions;
    camera?: CameraInput;
    /** start paused */
    paused?: boolean;
    /** 'view' (default): keys only while the view has focus; 'page': Space, F, P from anywhere but a text field */
    keys?: 'view' | 'page';
  }

  interface ParamSpec {
    name: keyof Params;
    unit: string;
    min: number;
    max: number;
    integer: boolean;
    default: number | string;
    /** the names of a choice parameter's values, else null */
    choices: string[] | null;
    help: string;
    /** the range as the messages word it: "[0, 1]" or "reflect|absorb" */
    range: string;
  }

  interface ActionArg {
    key: string;
    name: string;
    unit: string;
    min: number;
    max: number;
    integer: boolean;
    default: number | string | null;
    range: string;
    help: string;
    helpKo: string;
  }
  interface ActionSpec {
    name: ActionName;
    help: string;
    helpKo: string;
    text: string | null;
    flag: string | null;
    key: string | null;
    button: string | null;
    args: ActionArg[];
  }
  /** The rows of the core's action table (core/action_table.h); a later minor version may add rows. */
  type ActionName = 'fire' | 'jumpFish' | 'drop' | 'dent' | 'add' | 'loadMesh' | 'step' | 'line'
    | 'wall' | 'slits' | 'block' | 'disc' | 'medium' | 'source' | 'lineSource' | 'moveLab' | 'removeLab' | 'clearLab'
    | 'probe' | 'removeProbe' | 'clearProbes'
    | 'startIntensity' | 'intensityLine';

  interface Shot {
    /** degrees */
    elevation?: number;
    /** degrees */
    azimuth?: number;
    /** N s */
    force?: number;
    /** metres */
    radius?: number;
    /** kg/m^3 */
    density?: number;
  }
  interface FishJump {
    /** metres */
    x?: number;
    z?: number;
    /** degrees */
    heading?: number;
    /** m/s */
    speed?: number;
    /** degrees */
    angle?: number;
  }
  interface Drop {
    /** metres on the water */
    x?: number;
    z?: number;
    radius?: number;
    height?: number;
    /** kg/m^3 */
    density?: number;
  }
  /** The wave lab's items (metres, Hz, seconds, degrees); see the action table for ranges. */
  interface Segment { x0: number; z0: number; x1: number; z1: number }
  interface Wall extends Segment { t?: number }
  interface Slits extends Segment { n?: number; w?: number; d?: number; t?: number }
  interface DiscShape { x: number; z: number; r: number }
  interface Medium {
    shape?: 'box' | 'disc' | 'lens' | 'prism' | 'ramp';
    x0?: number; z0?: number; x1?: number; z1?: number; x2?: number; z2?: number;
    x?: number; z?: number; r?: number; w?: number;
    /** the speed factor, (0, 1] */
    s?: number;
  }
  interface Wave {
    /** Hz */
    f?: number;
    /** metres */
    a?: number;
    /** degrees */
    phase?: number;
    wave?: 'sine' | 'pulse' | 'packet';
    /** seconds of simulated time */
    start?: number;
    stop?: number;
  }
  interface PointSource extends Wave { x: number; z: number; vx?: number; vz?: number }
  interface LineSource extends Wave, Segment {}
  interface LabMove { id: number; dx?: number; dz?: number }
  interface LabItem {
    id: number;
    kind: 'wall' | 'slits' | 'block' | 'disc' | 'medium' | 'source' | 'lineSource';
    shape?: string;
    wave?: string;
    /** a source's: the wavelength (m) the core predicts for its f on open water (0 past the filter) */
    wavelength?: number;
    [key: string]: number | string | undefined;
  }
  /** a probe (metres on the water) and its newest recorded height h (m; NaN before the first step) */
  interface Probe {
    id: number;
    x: number;
    z: number;
    h: number;
  }
  /** the last steps' recording (at most 4096): t in simulated seconds, each probe's heights (NaN before it was placed) */
  interface ProbeSeries {
    t: Float64Array;
    series: Array<{ id: number; x: number; z: number; h: Float32Array }>;
  }
  /** The time-averaged intensity (intensity()): the mean of h^2 over the steps after `from`. */
  interface Intensity {
    on: boolean;
    from: number;
    steps: number;
    /** grid x grid means of h^2 (m^2), row-major (row = z); empty before startIntensity */
    field: Float32Array;
    /** the d sin(theta) = m lambda lines the view draws, metres */
    lines: { m: number; x0: number; z0: number; x1: number; z1: number }[];
    /** the mean the view calls strong: a^2 / 2 of the strongest sine source (m^2) */
    reference: number;
  }
  interface GallerySetup { name: string; title: string; titleKo: string; about: string; aboutKo: string; text: string }
  interface Dent {
    /** metres */
    x?: number;
    z?: number;
    depth?: number;
    radius?: number;
  }
  type FloaterKind = 'buoy' | 'boat' | 'duck' | 'mesh';
  interface Floater {
    kind: FloaterKind;
    /** metres on the water */
    x?: number;
    z?: number;
    /** degrees */
    heading?: number;
    /** the centre of mass above the rest level, metres (default: at its draft) */
    height?: number;
    /** a throw, m/s */
    vx?: number;
    vy?: number;
    vz?: number;
  }
  interface MeshOptions {
    name?: string;
    /** metres, the largest extent (default 1) */
    size?: number;
    /** kg/m^3 (default 500; below 1000 it floats) */
    density?: number;
    /** 1..64 (default 8) */
    spheres?: number;
  }
  interface MeshInfo {
    format: string;
    triangles: number;
    closed: boolean;
    volume: number;
    mass: number;
    spheres: number;
    coverage: number;
    excess: number;
    warnings: string[];
  }
  interface BodyKind {
    name: string;
    label: string;
    labelKo: string;
    motion: string;
    placeable: boolean;
    spheres: number;
    mass: number;
    help: string;
  }
  interface Body {
    id: number;
    kind: string;
    motion: string;
    mass: number;
    x: number; y: number; z: number;
    vx: number; vy: number; vz: number;
    touching: boolean;
    contacts: number;
    spheres: number;
    accelFactor: number;
    /** floaters only */
    tilt?: number;
    heading?: number;
    attitude?: [number, number, number, number];
    waterLevel?: number;
    /** the water's slope under a floater along x and z */
    waterSlopeX?: number;
    waterSlopeZ?: number;
  }
  interface Preset {
    name: 'cannon' | 'fish';
    values: ParamInput;
  }
  /** {row} or {column}: the grid's own floats; a segment in metres: bilinear samples. */
  type LineSpec =
    | { row: number }
    | { column: number }
    | { x0: number; z0: number; x1: number; z1: number; samples: number };
  type LineResult<S extends LineSpec> = S extends { row: number } | { column: number } ? Float32Array : Float64Array;

  interface FilterSpeed {
    wavelength: number;
    axis: number;
    diagonal: number;
    groupAxis: number;
    groupDiagonal: number;
  }
  interface Filter {
    kernel: Params['kernel'];
    dp: number;
    weights: number[];
    sum: number;
    symbolMin: number;
    symbolMax: number;
    /** the largest imaginary part of the filter's symbol (0 for a symmetric filter) */
    imagMax: number;
    growth: number;
    growthMode: [number, number];
    stable: boolean;
    marginal: boolean;
    problem: string;
    speedAxis: number;
    speedDiagonal: number;
    speeds: FilterSpeed[];
  }
  interface Memory {
    wasmBytes: number;
    /** the allocator's live bytes in the WASM heap (what a replaced or refused mesh gives back) */
    heapUsedBytes: number;
    snapshotBytes: number;
    gpuBytes: number;
    snapshotSeconds: number;
    snapshots: number;
    snapshotStep: number;
    snapshotWorstMs: number;
    snapshotMsPerSecond: number;
    snapshotSource: '' | 'read' | 'mirror';
  }
  type ContextState = 'running' | 'suspended' | 'waiting' | 'lost' | 'no-webgl';
  interface Impact {
    x: number;
    z: number;
    step: number;
  }
  interface Stats {
    backend: string;
    reason: string;
    renderer: string;
    grid: number;
    steps: number;
    bodies: number;
    stepMs: number;
    simMs: number;
    drawMs: number;
    frameMs: number;
    fps: number;
    paused: boolean;
    impacts: number;
    lastImpact: Impact | null;
    /** why an allowed unstable filter was stopped ("" while it runs) */
    stopped: string;
    resolution: number;
    meshLevel: number;
    meshCells: number;
    adaptStep: number;
    floaterLag: number;
    exaggeration: number;
    context: ContextState;
    contextNote: string;
  }
  interface ShotLine {
    start: [number, number, number];
    landing: { x: number; z: number } | null;
  }
  interface Benchmark {
    convolveMs: number;
    copyMs: number;
    ratio: number;
    /** the wave lab's pass with a medium of s = 0.5 over half the square */
    mediumMs: number;
    /** mediumMs / convolveMs */
    mediumRatio: number;
  }
  interface Recording {
    /** stops it; resolves with the clip */
    stop(): Promise<Blob>;
    /** the WebM clip, once stopped */
    done: Promise<Blob>;
    /** seconds since it started */
    elapsed(): number;
    readonly recording: boolean;
  }

  /** One playground: what Sumyeon.create resolves to. */
  interface Playground {
    /** messages about options left out (bad URL values), for the page to show */
    readonly messages: string[];
    /** the canvas it draws into */
    readonly canvas: HTMLCanvasElement;
    /** frames the last lineAsync() read took */
    readonly lineFrames?: number;

    specs(): ParamSpec[];
    get(): ParamValues;
    filter(): Filter;
    /** all or nothing: a bad value throws a RangeError naming it and its range */
    set(params: ParamInput): void;
    actions(): ActionSpec[];
    fire(shot?: Shot): void;
    jumpFish(options?: FishJump): void;
    drop(options?: Drop): void;
    /** places a floater; returns its id */
    add(options: Floater): number;
    loadMesh(file: Blob | ArrayBuffer | ArrayBufferView, options?: MeshOptions): Promise<MeshInfo>;
    kinds(): BodyKind[];
    dent(options?: Dent): void;
    /** the wave lab: each placing call returns the item's id */
    wall(options: Wall): number;
    slits(options: Slits): number;
    block(options: Segment): number;
    disc(options: DiscShape): number;
    medium(options: Medium): number;
    source(options: PointSource): number;
    lineSource(options: LineSource): number;
    moveLab(options: LabMove): void;
    removeLab(id: number): void;
    clearLab(): void;
    lab(): LabItem[];
    /** the gallery of setups */
    setups(): GallerySetup[];
    /** opens a setup: a gallery name, a setup's JSON text or the object; a bad one throws a RangeError */
    setup(setup: string | object): void;
    /** the scene as a setup's JSON text */
    setupText(): string;
    /** a probe at {x, z} (m): its id; at most 8 at once */
    probe(options: { x: number; z: number }): number;
    removeProbe(id: number | { id: number }): void;
    clearProbes(): void;
    probes(): Probe[];
    probeSeries(): ProbeSeries;
    /** probeSeries() as CSV: t,probe_<id>_x<x>_z<z>,... and a row a step */
    probeCSV(): string;
    bodies(): Body[];
    energy(): number;
    presets(): Preset[];
    /** runs n fixed steps now, paused or not (default 1) */
    /** runs n fixed steps (default 1); up to 400 now, more across frames: resolves to n once done.
     * {now: true} asks for them now (refused above 400). */
    step(n?: number, options?: { now?: boolean }): Promise<number>;
    pause(): void;
    resume(): void;
    reset(): void;
    /** a copy of h[t]: grid x grid floats, row-major (row = z), metres from rest */
    heights(): Float32Array;
    line<S extends LineSpec>(spec: S): LineResult<S>;
    lineAsync<S extends LineSpec>(spec: S): Promise<LineResult<S>>;
    memory(): Memory;
    stats(): Stats;
    shotLine(): ShotLine;
    camera(): Camera;
    /** camera()'s own object goes back as it is (its eye and target are left out) */
    setCamera(camera: CameraInput | Camera): void;
    resetView(): void;
    /** returns what is drawn now */
    view(options?: ViewOptions): Required<ViewOptions>;
    /** after every change made through the API; returns an off() */
    onChange(fn: (playground: Playground) => void): () => boolean;
    /** after every drawn frame; returns an off() */
    onFrame(fn: (playground: Playground) => void): () => boolean;
    syncTiming(on: boolean): void;
    /** the gpu backend only; throws on the cpu backend */
    benchmark(iterations?: number): Benchmark;
    /** a link that restores this setup; `base`: default this page's address */
    shareLink(base?: string): string;
    /** an <iframe> of the embed player with this setup */
    embedSnippet(embedUrl?: string, title?: string): string;
    /** the view as a PNG, taken after the next frame, drawn at the view's full resolution (CSS
     *  size x devicePixelRatio, not the adaptive scale) times scale, 0.25 to 4 (default 1) */
    savePNG(options?: { scale?: number }): Promise<Blob>;
    /** WebM through MediaRecorder; seconds in (0, 600] stops it by itself */
    record(options?: { seconds?: number }): Recording;
    /** gives everything back: loop, listeners, GL objects, core memory, the canvas it made */
    destroy(): void;
    /** starts (again) the mean of h^2 over the steps after `from` (default now) */
    startIntensity(options?: { from?: number } | number): void;
    intensity(): Intensity;
    /** the mean of h^2 along a line, as line(spec) gives h[t] */
    intensityLine<S extends LineSpec>(spec: S): LineResult<S>;
    /** intensityLine(spec) as CSV: distance_m, x_m, z_m, mean_h2_m2 */
    intensityCSV(spec: LineSpec): string;
  }

  /** A canvas, an element to fill with a new canvas, or a selector. */
  type Target = HTMLCanvasElement | Element | string;
  function create(target: Target, options?: CreateOptions): Promise<Playground>;
  /** the package's version (the CMake project's) */
  const version: string;
  /** shared by every copy of the scripts on a page */
  const registry: {
    readonly canvases: WeakMap<HTMLCanvasElement, Playground | 'starting'>;
    readonly instances: Set<Playground>;
    budget: number;
  };

  /** The iframe player's postMessage protocol, version 1 (web/README.md, "The iframe player"). */
  namespace Embed {
    /** the player's own calls and the core's actions; a later minor version may add calls */
    type Call =
      | 'set' | 'get' | 'filter' | 'pause' | 'resume' | 'reset' | 'stats'
      | 'camera' | 'setCamera' | 'resetView' | 'shareLink' | 'energy' | 'probes' | 'probeSeries' | 'probeCSV'
      | ActionName;
    /** a value as JSON carries it: typed arrays as lists */
    type Json<T> = T extends ArrayBufferView ? number[] : T;
    /** a call's arguments: its method's; a row of the action table the playground has no method for takes one object */
    type Args<C extends Call> = C extends keyof Playground
      ? Playground[C] extends (...args: infer A) => unknown ? A : never
      : [values?: Record<string, number | string>];
    type Value<C extends Call> = C extends keyof Playground
      ? Playground[C] extends (...args: never[]) => infer R ? (Json<Awaited<R>> extends infer V ? (V extends void ? null : V) : never) : never
      : unknown;
    /** host -> player: a call and its arguments, as the playground's method takes them */
    type Request<C extends Call = Call> = C extends Call
      ? { type: `sumyeon:${C}`; id: string | number; args: Args<C> }
      : never;
    /** player -> host: the reply, to the requesting window and origin only */
    type Result<C extends Call = Call> = C extends Call
      ? | { type: 'sumyeon:result'; protocol: 1; id: string | number; ok: true; value: Value<C> }
        | { type: 'sumyeon:result'; protocol: 1; id: string | number; ok: false; error: string }
      : never;
    interface EventDetails {
      ready: { version: string; grid: number };
      /** a body's first touch of the water */
      impact: Impact;
      error: { message: string };
    }
    /** player -> host: to the parent, when its origin is allowed */
    type Event<E extends keyof EventDetails = keyof EventDetails> = {
      [K in E]: { type: 'sumyeon:event'; protocol: 1; event: K; detail: EventDetails[K] };
    }[E];
    /** anything the player sends */
    type Message = Result | Event;
  }
}

/** panel.js: the control panel, readouts and messages of the playground page. */
declare namespace SumyeonPanel {
  interface Options {
    lang?: 'en' | 'ko';
    mode?: 'compact' | 'full';
    /** where embed.html is, for the Share group's embed code */
    embedUrl?: string;
    /** false: no cross-section strip */
    strip?: boolean;
    /** what the readouts show: nothing, the one line, the line and Details (default) */
    readouts?: Readouts;
  }
  type Readouts = 'none' | 'line' | 'full';
  interface ReadoutsOptions {
    lang?: 'en' | 'ko';
    readouts?: Readouts;
    /** the page chose the mode (no readouts-default class: fullscreen keeps it) */
    given?: boolean;
    /** a prefix for the ids it makes */
    prefix?: string;
  }
  interface Panel {
    destroy(): void;
  }
  function attach(playground: Sumyeon.Playground, panel: HTMLElement, readouts: HTMLElement | null, options?: Options): Panel;
  /** the readouts alone, without a panel (embed.html's panel=none&readouts=line) */
  function attachReadouts(playground: Sumyeon.Playground, readouts: HTMLElement | null, options?: ReadoutsOptions): { destroy(): void };
  const READOUTS: readonly Readouts[];
  function showMessage(container: HTMLElement, text: string, isError?: boolean, lang?: 'en' | 'ko'): HTMLElement;
  /** seconds for a wave's height to fall to 1% at this Dp and step (null at Dp 1: never) */
  function lifetimeSeconds(dp: number, dt: number): number | null;
  function pageWords(doc: Document, lang?: 'en' | 'ko'): void;
  /** true on a touch screen without a mouse: the words speak of drags and pinches, not keys */
  function coarsePointer(): boolean;
}

/** dispersion.js: the filter lab's plots (the speeds of the current filter), for any page. */
declare namespace SumyeonDispersion {
  interface Ring {
    start: number;
    centre: { x: number; z: number };
    radius: number;
  }
  interface Drawn {
    filter: Sumyeon.Filter;
    axis: unknown[];
    diagonal: unknown[];
    polar: unknown;
    /** during a ring test: its steps, the measured radii (cells) and speeds against the predicted */
    ring: {
      steps: number;
      measured: { axis: number; diagonal: number } | null;
      speed: { axis: number; diagonal: number } | null;
      predictedSpeed: { axis: number; diagonal: number };
    } | null;
  }
  interface Lab {
    /** what the last draw drew */
    last: Drawn | null;
    draw(): Drawn | null;
    /** {wavelength} (cells): the polar plot's wavelength */
    set(values: { wavelength?: number }): Drawn | null;
    /** resets the water and drops a sphere at the centre; the ring's measured radii follow it */
    ringTest(options?: { radius?: number }): Drawn | null;
    destroy(): void;
  }
  /** keeps the canvas drawn for the playground (every change, and every `every` ms during a ring test) */
  function attach(playground: Sumyeon.Playground, canvas: HTMLCanvasElement,
    options?: { wavelength?: number; every?: number; lang?: 'en' | 'ko' }): Lab;
  function draw(canvas: HTMLCanvasElement, playground: Sumyeon.Playground,
    options?: { wavelength?: number; ring?: Ring | null; filter?: Sumyeon.Filter; lang?: 'en' | 'ko' }): Drawn;
  /** phase and group speed in cells a step, for a wavelength in cells and a direction in radians from +x */
  function speeds(weights: readonly number[], dp: number, wavelength: number, direction: number): { phase: number; group: number };
  /** the ring's radius along the axes and the diagonals, cells; null where the field is flat */
  function measureRing(playground: Sumyeon.Playground, centre?: { x: number; z: number }, from?: number): { axis: number; diagonal: number } | null;
  /** Re S(k) of the nine weights (row-major) */
  function symbol(weights: readonly number[], kx: number, ky: number): number;
  /** @internal the panel's Filter lab group (panel.js builds it) */
  function panelGroup(...args: unknown[]): unknown;
  /** @internal the parameters the panel's Filter lab group holds */
  const labParams: readonly string[];
}

/** section_plot.js: the live cross-section along the shot's line. */
declare namespace SumyeonSection {
  /** scale: metres above and below rest (default: follows the field); axis, landing: the words for the axis and the landing line */
  function draw(canvas: HTMLCanvasElement, playground: Sumyeon.Playground,
    options?: { scale?: number; axis?: string; landing?: string }): void;
  /** the cross-section as a data table, read when asked: a Promise of a <table> */
  function table(doc: Document, playground: Sumyeon.Playground,
    words: { caption: string; distance: string; height: string }, spacing?: number): Promise<HTMLTableElement>;
  /** @internal the panel's button that shows and hides the table */
  function tableToggle(doc: Document, playground: Sumyeon.Playground, t: object, ids: { button: string; holder: string }): HTMLElement;
}

/** narrator.js: a polite live region that says what happens in the scene (at most a sentence every MIN_GAP_MS). */
declare namespace SumyeonNarrator {
  function attach(playground: Sumyeon.Playground, options?: { lang?: 'en' | 'ko'; container?: HTMLElement }):
    { element: HTMLElement; said: string[]; detach(): void };
  const MIN_GAP_MS: number;
}

/** wave_meter.js (in panel.js): the panel's wave meter and stopwatch on simulated time. */
declare namespace SumyeonWaveMeter {
  interface Stopwatch {
    tick(): void; start(): void; stop(): void; reset(): void;
    /** the reading now, s of simulated time; lap() keeps it in laps */
    lap(): number; seconds(): number;
    readonly running: boolean; laps: number[]; destroy(): void;
  }
  /** a stopwatch counting the playground's simulated time (steps x dt) */
  function stopwatch(playground: Sumyeon.Playground): Stopwatch;
  /** plots the first two probes over the last WINDOW_S seconds */
  function draw(canvas: HTMLCanvasElement, series: Sumyeon.ProbeSeries, words: object): void;
  /** the recent samples as a data table */
  function table(doc: Document, playground: Sumyeon.Playground, words: object): HTMLTableElement;
  /** @internal the panel's part */
  function part(panel: object): HTMLElement;
  const WINDOW_S: number;
}

/** sumyeon-auto.js: one script tag turns every <div data-sumyeon> into a playground. */
declare namespace SumyeonAuto {
  /** mounts one element added later; resolves to its playground */
  function mount(element: HTMLElement): Promise<Sumyeon.Playground>;
  /** mounts every [data-sumyeon] of the page (the script does this once by itself) */
  function mountAll(): void;
  /** resolves once the scripts it needs are loaded */
  function ready(): Promise<void>;
}

interface HTMLElement {
  /** auto-mount: the element's playground (a Promise while it starts) */
  sumyeon?: Sumyeon.Playground | Promise<Sumyeon.Playground>;
}

interface Window {
  Sumyeon: typeof Sumyeon;
  SumyeonPanel: typeof SumyeonPanel;
  SumyeonAuto: typeof SumyeonAuto;
  SumyeonDispersion: typeof SumyeonDispersion;
  SumyeonNarrator: typeof SumyeonNarrator;
  SumyeonSection: typeof SumyeonSection;
  SumyeonWaveMeter: typeof SumyeonWaveMeter;
  /** set before sumyeon-auto.js loads: it adds no stylesheet of its own */
  __sumyeonNoStyle?: boolean;
}
