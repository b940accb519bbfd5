// Every word the panel, the readouts and the cross-section strip show, in English and Korean:
// the labels of the core's parameters, their units, the choices, the Korean tooltips (the
// English ones are the core's own help), the messages. web/panel.js reads them through
// SumyeonPanelText.for(lang); nothing on the page is typed in one language only.
(function (global) {
  'use strict';

  const en = {
    title: 'Sumyeon', lede: 'Fire a shell or make the fish jump: watch the crater, the column and the wave.',
    hintMouse: 'Drag to turn, wheel to zoom, click the water to drop a ball. Space fires, F: fish, P: pause.',
    hintTouch: 'Drag to turn, pinch to zoom, tap the water to drop a ball.',
    cannon: 'Cannon', water: 'Water', fire: 'Fire (Space)', fireShort: 'Fire', fish: 'Fish jump (F)',
    fishShort: 'Fish jump', reset: 'Reset', resetView: 'Reset view', pause: 'Pause (P)', resume: 'Resume (P)',
    step: 'One step', presetCannon: 'Paper: cannon (AF 0, Dp 0.95)', presetFish: 'Paper: fish (AF -0.3, Dp 0.90)',
    presets: 'The paper\'s two experiments',
    afLine: 'The push a body gives the water: above 0 its wave grows, below 0 it dies sooner. −1 to 1.',
    dpLine: 'How long waves last: 0 gone at once, 1 forever. 0 to 1.',
    lifetime: (s) => 'Now 1% is left after ' + s + ' s.',
    lifetimeNever: 'Now they never die out.', lifetimeNow: 'Now they vanish in one step.',
    shellGroup: 'Shell and equation (3)', fishGroup: 'Fish', simulation: 'Simulation', objects: 'Floating objects',
    look: 'Light and view', share: 'Share', more: 'More parameters', filterLab: 'Filter lab',
    waveLab: 'Wave lab', labSetup: 'Setup', labOpen: 'Open', labClear: 'Clear the lab', labSave: 'Save as a file',
    labFile: 'Open a setup file',
    spheres: 'Show bounding spheres', trajectory: 'Show predicted trajectory',
    strip: 'Cross-section strip on the view', stripScale: 'Strip height scale', exaggeration: 'Height exaggeration',
    kind: 'Kind', place: 'Place', loadMesh: 'Load a mesh (OBJ, STL, glTF)', placed: 'Placed', meshLoaded: 'Loaded',
    meshInfo: (n, c) => n + ' spheres, coverage ' + c,
    copyLink: 'Copy link', copyEmbed: 'Copy embed code', savePng: 'Save PNG', record: 'Record clip',
    stop: 'Stop', fullscreen: 'Fullscreen', copied: 'Copied', recording: 'Recording', dismiss: 'Dismiss',
    details: 'Details', lessDetails: 'Less',
    // The readouts: one line, the rest behind Details.
    readStep: 'step', readPaused: 'paused', readFps: 'fps', readHeight: 'heights',
    readFrame: 'frame', readSim: 'simulation', readPerStep: 'a step', readDraw: 'drawing',
    readResolution: 'resolution', readMesh: 'mesh', readGrid: 'grid', readRenderer: 'renderer',
    // The strip.
    pageTitle: 'Sumyeon — water surface playground', stage: '3D view of the water', controls: 'Controls',
    viewMouse: 'Water surface; drag to turn, wheel to zoom, click to drop a ball',
    viewTouch: 'Water surface; drag to turn, pinch to zoom, tap to drop a ball',
    stripLabel: 'Height of the water along the line of the shot, by distance from the cannon',
    stripAxis: 'distance from the cannon', stripLanding: 'landing',
    // What happens, said in the polite live region (web/narrator.js).
    liveShell: (d, depth) => 'Shell landed ' + d + ' m from the cannon; crater ' + depth + ' m deep.',
    liveLanded: (d) => 'A sphere landed ' + d + ' m from the cannon.',
    liveFishLeaps: 'The fish leaps.', liveFishDives: 'The fish dives back in.',
    liveFarWall: 'The waves reach the far wall.', liveRegion: 'What happens in the water',
    stripTable: 'Cross-section as a table', stripTableHide: 'Hide the table',
    stripTableCaption: 'Height of the water along the line of the shot',
    stripTableDistance: 'Distance from the cannon (m)', stripTableHeight: 'Height (cm)',
    // Errors: the control's label and its range, one sentence.
    range: (label, lo, hi, unit) => label + ' must be from ' + lo + ' to ' + hi + (unit ? ' ' + unit : '') + '.',
    refused: (label, why) => label + ': ' + why,
    notNumber: (label) => label + ' needs a number.',
    // The wave lab's top view (web/lab_view.js).
    topView: 'The water seen from above, the lab drawn on it; the cannon\'s wall at the top',
    topTools: 'Drawing tools', topWall: 'Wall', topSlits: 'Slits', topBlock: 'Block', topDisc: 'Disc', topSource: 'Source',
    topLineSource: 'Line source', topMediumBox: 'Shallow box', topMediumDisc: 'Shallow disc', topMove: 'Move',
    topDelete: 'Delete', topTape: 'Tape measure', topSection: 'Cross-section', topProbe: 'Probe',
    topHint: 'Pick a tool, then drag on the water (click for a source or a probe, or to delete). x runs right, z down: the cannon\'s wall at the top, as the 3D view first shows it.',
    topCannon: 'cannon', topPlaced: 'Placed', topMoved: 'Moved', topDeleted: 'Deleted', topNothing: 'Nothing there to pick.',
    topTapeRead: (m, n, lambda) => m + ' m = ' + n + ' wavelengths (λ = ' + lambda + ' m, the first sine source)',
    topTapeMetres: (m) => m + ' m (no sine source: no wavelength)',
    topSectionLabel: 'Height of the water along the drawn line, from A to B', topSectionAxis: 'distance from A',
    topSectionNone: 'Draw a line with the cross-section tool first.', topSaveCsv: 'Save CSV',
    topTable: 'Drawn cross-section as a table', topTableCaption: 'Height of the water along the drawn line',
    topTableDistance: 'Distance from A (m)',
    topLegend: 'Pale: crests, dark: troughs; black: walls; orange: sources; yellow dashes: shallow water.',
    topKeys: 'By keyboard: arrows move the cross-hair (Shift: farther), Enter or Space presses there (a drawing tool: once to start, once to end), Escape lets go.',
    topKeysRole: 'drawing area', topKeysCancelled: 'Let go.',
    topKeysAt: (x, z) => 'At x ' + x + ' m, z ' + z + ' m', topKeysFrom: (x, z) => 'from x ' + x + ' m, z ' + z + ' m',
    topKeysStarted: (x, z) => 'Started at x ' + x + ' m, z ' + z + ' m: move and press again to end.',
    // The wave meter and the stopwatch (web/wave_meter.js).
    meter: 'Wave meter', meterPlot: (a, b) => 'Height against simulated time at probe 1' + (b ? ' and probe 2' : '') + (a ? '' : ' (no probe yet)'),
    meterNone: 'No probe yet: give x and z and press Add probe.', meterAdd: 'Add probe', meterX: 'x (m)', meterZ: 'z (m)',
    meterProbe: (k) => 'Probe ' + k, meterRemove: (k) => 'Remove probe ' + k, meterCsv: 'Save CSV',
    meterTable: 'Show as a table', meterTableHide: 'Hide the table',
    meterTableCaption: 'Recent heights at the probes (mm) against simulated time (s)', meterTime: 'Time (s)',
    meterHeight: (k) => 'Probe ' + k + ' (mm)', meterAxisT: 'simulated time (s)', meterAxisH: 'height (mm)',
    watch: 'Stopwatch (simulated time)', watchStart: 'Start', watchStop: 'Stop', watchReset: 'Reset', watchLap: 'Lap',
    watchLapN: (k, s) => 'Lap ' + k + ': ' + s + ' s',
    // The wave lab's intensity view (web/panel_intensity.js).
    intensityView: 'Intensity (mean of height², d sin θ = mλ lines)', intensityRestart: 'Restart averaging',
  };

  const ko = {
    title: '수면 (Sumyeon)', lede: '포탄을 쏘거나 물고기를 뛰게 하고 구덩이, 물기둥, 파동을 보세요.',
    hintMouse: '드래그로 회전, 휠로 확대, 물을 클릭하면 공이 떨어집니다. Space 발사, F 물고기, P 일시정지.',
    hintTouch: '드래그로 회전, 두 손가락으로 확대, 물을 누르면 공이 떨어집니다.',
    cannon: '대포', water: '수면', fire: '발사 (Space)', fireShort: '발사', fish: '물고기 점프 (F)',
    fishShort: '물고기 점프', reset: '초기화', resetView: '시점 초기화', pause: '일시정지 (P)', resume: '계속 (P)',
    step: '한 스텝', presetCannon: '논문: 대포 (AF 0, Dp 0.95)', presetFish: '논문: 물고기 (AF -0.3, Dp 0.90)',
    presets: '논문의 두 실험',
    afLine: '물체가 물을 미는 세기: 0보다 크면 파동이 커지고, 작으면 더 빨리 잦아듭니다. −1에서 1까지.',
    dpLine: '파동이 남는 시간: 0이면 바로 사라지고 1이면 영원히 남습니다. 0에서 1까지.',
    lifetime: (s) => '지금은 ' + s + '초 뒤 1%가 남습니다.',
    lifetimeNever: '지금은 사라지지 않습니다.', lifetimeNow: '지금은 한 스텝 만에 사라집니다.',
    shellGroup: '포탄과 식 (3)', fishGroup: '물고기', simulation: '시뮬레이션', objects: '떠 있는 물체',
    look: '빛과 시점', share: '공유', more: '추가 매개변수', filterLab: '필터 실험실',
    waveLab: '파동 실험실', labSetup: '실험', labOpen: '열기', labClear: '실험 지우기', labSave: '파일로 저장',
    labFile: '실험 파일 열기',
    spheres: '경계 구 보기', trajectory: '예상 궤적 보기',
    strip: '화면 아래 단면 띠', stripScale: '단면 띠의 높이 눈금', exaggeration: '높이 과장',
    kind: '종류', place: '놓기', loadMesh: '메시 불러오기 (OBJ, STL, glTF)', placed: '놓음', meshLoaded: '불러옴',
    meshInfo: (n, c) => '구 ' + n + '개, 덮는 비율 ' + c,
    copyLink: '링크 복사', copyEmbed: '임베드 코드 복사', savePng: 'PNG 저장', record: '영상 녹화',
    stop: '정지', fullscreen: '전체 화면', copied: '복사됨', recording: '녹화 중', dismiss: '닫기',
    details: '자세히', lessDetails: '간단히',
    readStep: '스텝', readPaused: '일시정지', readFps: '프레임/초', readHeight: '높이',
    readFrame: '프레임', readSim: '시뮬레이션', readPerStep: '스텝당', readDraw: '그리기',
    readResolution: '해상도', readMesh: '수면 메시', readGrid: '격자', readRenderer: '렌더러',
    pageTitle: '수면 (Sumyeon) — 물의 표면 놀이터', stage: '물의 3D 화면', controls: '조작판',
    viewMouse: '수면: 드래그로 회전, 휠로 확대, 클릭하면 공이 떨어짐',
    viewTouch: '수면: 드래그로 회전, 두 손가락으로 확대, 누르면 공이 떨어짐',
    stripLabel: '발사 방향을 따라 대포에서 잰 거리별 수면의 높이',
    stripAxis: '대포에서의 거리', stripLanding: '착수 지점',
    liveShell: (d, depth) => '포탄이 대포에서 ' + d + ' m 떨어진 곳에 떨어졌습니다. 구덩이 깊이 ' + depth + ' m.',
    liveLanded: (d) => '구가 대포에서 ' + d + ' m 떨어진 곳에 떨어졌습니다.',
    liveFishLeaps: '물고기가 뛰어오릅니다.', liveFishDives: '물고기가 물속으로 돌아갑니다.',
    liveFarWall: '물결이 맞은편 벽에 닿았습니다.', liveRegion: '물에서 일어나는 일',
    stripTable: '단면을 표로 보기', stripTableHide: '표 숨기기',
    stripTableCaption: '발사 방향을 따라 잰 수면의 높이',
    stripTableDistance: '대포에서의 거리 (m)', stripTableHeight: '높이 (cm)',
    range: (label, lo, hi, unit) => label + ': ' + lo + '에서 ' + hi + (unit ? ' ' + unit : '') + ' 사이의 값이어야 합니다.',
    refused: (label) => label + ': 지금의 다른 설정과 함께 쓸 수 없는 값입니다.',
    notNumber: (label) => label + ': 숫자를 넣어 주세요.',
    topView: '위에서 본 수면과 그 위에 그린 실험; 대포가 있는 벽이 위쪽',
    topTools: '그리기 도구', topWall: '벽', topSlits: '슬릿', topBlock: '상자', topDisc: '원판', topSource: '파원',
    topLineSource: '선 파원', topMediumBox: '얕은 상자', topMediumDisc: '얕은 원', topMove: '옮기기',
    topDelete: '지우기', topTape: '줄자', topSection: '단면', topProbe: '측정점',
    topHint: '도구를 고르고 수면 위를 드래그하세요 (파원, 측정점, 지우기는 클릭). x는 오른쪽, z는 아래쪽: 처음 3D 화면처럼 대포가 있는 벽이 위쪽입니다.',
    topCannon: '대포', topPlaced: '놓음', topMoved: '옮김', topDeleted: '지움', topNothing: '거기에는 고를 것이 없습니다.',
    topTapeRead: (m, n, lambda) => m + ' m = 파장 ' + n + '개 (λ = ' + lambda + ' m, 첫 사인 파원)',
    topTapeMetres: (m) => m + ' m (사인 파원이 없어 파장 없음)',
    topSectionLabel: 'A에서 B까지 그린 선을 따라 잰 수면의 높이', topSectionAxis: 'A에서의 거리',
    topSectionNone: '먼저 단면 도구로 선을 그으세요.', topSaveCsv: 'CSV 저장',
    topTable: '그린 단면을 표로 보기', topTableCaption: '그린 선을 따라 잰 수면의 높이',
    topTableDistance: 'A에서의 거리 (m)',
    topLegend: '밝은 곳: 마루, 어두운 곳: 골; 검정: 벽; 주황: 파원; 노란 점선: 얕은 물.',
    topKeys: '키보드로: 화살표로 십자선을 옮기고 (Shift: 더 멀리), Enter나 Space로 그 자리를 누릅니다 (그리기 도구는 한 번 눌러 시작, 한 번 더 눌러 끝), Escape로 놓습니다.',
    topKeysRole: '그리기 영역', topKeysCancelled: '놓았습니다.',
    topKeysAt: (x, z) => '위치 x ' + x + ' m, z ' + z + ' m', topKeysFrom: (x, z) => '시작 x ' + x + ' m, z ' + z + ' m',
    topKeysStarted: (x, z) => 'x ' + x + ' m, z ' + z + ' m에서 시작: 옮긴 뒤 한 번 더 눌러 끝내세요.',
    meter: '파고계', meterPlot: (a, b) => '탐침 1' + (b ? '과 탐침 2' : '') + '의 높이를 시뮬레이션 시간에 따라 그린 그래프' + (a ? '' : ' (탐침 없음)'),
    meterNone: '아직 탐침이 없습니다: x와 z를 넣고 탐침 추가를 누르세요.', meterAdd: '탐침 추가', meterX: 'x (m)', meterZ: 'z (m)',
    meterProbe: (k) => '탐침 ' + k, meterRemove: (k) => '탐침 ' + k + ' 지우기', meterCsv: 'CSV로 저장',
    meterTable: '표로 보기', meterTableHide: '표 숨기기',
    meterTableCaption: '탐침의 최근 높이 (mm), 시뮬레이션 시간 (s)에 따라', meterTime: '시간 (s)',
    meterHeight: (k) => '탐침 ' + k + ' (mm)', meterAxisT: '시뮬레이션 시간 (s)', meterAxisH: '높이 (mm)',
    watch: '초시계 (시뮬레이션 시간)', watchStart: '시작', watchStop: '멈춤', watchReset: '초기화', watchLap: '구간',
    watchLapN: (k, s) => '구간 ' + k + ': ' + s + '초',
    intensityView: '세기 (높이² 평균, d sin θ = mλ 선)', intensityRestart: '평균 다시 시작',
  };

  // The core's parameters: [English label, Korean label, Korean tooltip]. The English
  // tooltip is the core's help (params.cpp).
  const PARAMS = {
    grid: ['Grid size', '격자 크기', '한 변의 높이장 꼭짓점 수 (N x N)'],
    size: ['Water size', '수면 크기', '물 정사각형의 한 변'],
    dt: ['Time step', '시간 간격', '시뮬레이션의 고정 스텝'],
    dp: ['Dp (damping)', 'Dp (감쇠)', '논문의 Dp: 파동의 수명 (0 = 다음 스텝에 사라짐, 1 = 사라지지 않음)'],
    kernel: ['Filter C(i,j)', '필터 C(i,j)', '3x3 필터: 4-이웃, 8-이웃, 등방, 사용자 지정 가중치, iWave'],
    isoSpeed: ['Iso filter speed c', '등방 필터 속도 c', '등방 필터의 긴 파동 속도 (Dp 1에서 0.866까지 안정)'],
    iwaveGain: ['iWave gain', 'iWave 이득', 'iWave 필터의 이득 (Dp 1에서 1.244까지 안정)'],
    allowUnstable: ['Allow an unstable filter', '불안정한 필터 허용', '안정성 검사가 거부한 필터도 실행 (발산하면 멈추고 알림)'],
    boundary: ['Border', '경계', '경계: 반사 (수영장 벽) 또는 흡수 (열린 물, 흡수층)'],
    sponge: ['Sponge width', '흡수층 폭', '흡수 경계의 띠 폭'],
    af: ['AF (acceleration factor)', 'AF (가속 계수)', '논문의 AF: 식 (3)의 가속 계수 (고정 방식)'],
    afMode: ['AF mode', 'AF 방식', 'AF를 그대로 쓰기 (고정) 또는 닿는 순간의 질량과 속도로 정하기 (물리)'],
    afCoeff: ['Physical AF coefficient', '물리 AF 계수', '물리 AF = 계수 x ln(질량 x 속도 / 기준 운동량), [-1, 1]로 제한'],
    afRef: ['AF zero momentum', 'AF 0 운동량', '물리 AF가 0이 되는 닿는 순간의 운동량 (논문의 포탄)'],
    afForm: ['Equation (3) form', '식 (3)의 형태', '식 (3): 구 아래에서 h[t-1]을 바꾸는 방법'],
    softness: ['Imprint edge', '자국 가장자리', '구 자국의 부드러운 가장자리 폭 (0 = 꼭짓점마다 딱 끊김)'],
    volume: ['Water volume', '수량', '보존: 구가 밀어낸 물이 둘레로 감; 보존 안 함: 사라짐'],
    elevation: ['Launch angle', '발사각', '수평선 위로 대포의 발사 각도'],
    azimuth: ['Steering angle', '조준 방위각', '+z (물 건너편)에서 +x 쪽으로 대포의 방향'],
    force: ['Launch impulse', '발사 충격량', '발사 충격량 J; 포탄은 v0 = J / 질량으로 떠남'],
    radius: ['Shell size', '포탄 크기', '포탄의 반지름'],
    density: ['Shell density', '포탄 밀도', '포탄 밀도 (물보다 무거워 가라앉음); 질량 = 밀도 x 4/3 파이 r^3'],
    material: ['Shell material', '포탄 재질', '포탄 재질: 사용자 지정은 밀도를 씀; 벽돌 1900, 돌 2600, 철 7200, 강철 7850, 납 11340 kg/m³'],
    fishSpeed: ['Fish speed', '물고기 속도', '물고기가 출발점을 떠나는 속도'],
    fishAngle: ['Fish leap angle', '물고기 도약각', '수평선 위로 물고기의 도약 각도'],
    fishSpheres: ['Fish bounding spheres', '물고기 경계 구', '물고기의 경계 구: 논문의 세 개 (그림 9), 또는 메시에 맞춘 3, 8, 16개'],
    stepsPerFrame: ['Steps per frame (at most)', '프레임당 최대 스텝', '고정 스텝 시계: 화면 한 프레임에 하는 최대 스텝 수'],
    backend: ['Backend', '백엔드', '브라우저에서 합성곱을 계산하는 곳 (자동은 가능하면 GPU)'],
    resolution: ['Resolution (0 = adaptive)', '해상도 (0 = 자동)', '화면 픽셀 대비 그리기 버퍼의 비율: 0이면 프레임 속도에 맞춰 조절'],
    caustics: ['Caustics on the floor', '바닥의 빛무늬 (커스틱)', '파동이 굴절시킨 햇빛이 수영장 바닥에 모이는 무늬 (그리기만)'],
    underwater: ['Underwater view', '수중 시점', '켬: 카메라가 수면 아래로 내려가 수영장 안을 봄 (그리기만)'],
    snapshot: ['Context-loss snapshot', '컨텍스트 손실 대비 스냅샷', 'GPU 수면의 스냅샷: GPU에서 읽기, 또는 매 스텝 따라가는 CPU 복사본'],
    floatCoupling: ['How floaters press', '뜨는 물체가 누르는 방식', '압력: 물체 아래 물이 선체 모양에서 쉬어 가만히 뜬 물체는 주변을 흔들지 않음; 자국: 포탄처럼 표 1의 자국과 둘레'],
  };
  for (const w of ['w00', 'w01', 'w02', 'w10', 'w11', 'w12', 'w20', 'w21', 'w22']) {
    const i = Number(w[2]) - 1, j = Number(w[1]) - 1;
    PARAMS[w] = ['Weight C(' + i + ', ' + j + ')', '가중치 C(' + i + ', ' + j + ')',
      '사용자 지정 필터의 가중치 C(' + i + ', ' + j + ')'];
  }

  // Choices: [English, Korean] shown for each value (the value itself is the API's).
  const CHOICES = {
    '4': ['4 neighbours', '4-이웃'], '8': ['8 neighbours', '8-이웃'], iso: ['isotropic (iso)', '등방 (iso)'],
    custom: ['custom', '사용자 지정'], iwave: ['iWave', 'iWave'],
    no: ['no', '아니요'], yes: ['yes', '예'], off: ['off', '끔'], on: ['on', '켬'],
    reflect: ['reflect (pool walls)', '반사 (수영장 벽)'], absorb: ['absorb (open water)', '흡수 (열린 물)'],
    fixed: ['fixed', '고정'], physical: ['physical (mass and speed)', '물리 (질량과 속도)'],
    offset: ['offset (the rejected first form)', 'offset (기각된 첫 형태)'], push: ['push', '밀기 (push)'],
    body: ['body', '물체 (body)'], share: ['share', '나눔 (share)'],
    keep: ['kept (a rim)', '보존 (둘레로)'], free: ['free (lost)', '보존 안 함'],
    brick: ['brick', '벽돌'], stone: ['stone', '돌'], iron: ['iron', '철'], steel: ['steel', '강철'], lead: ['lead', '납'],
    paper: ['the paper\'s three', '논문의 세 개'], fit3: ['3 fitted', '맞춘 3개'], fit8: ['8 fitted', '맞춘 8개'],
    fit16: ['16 fitted', '맞춘 16개'],
    auto: ['auto', '자동'], gpu: ['GPU', 'GPU'], cpu: ['CPU', 'CPU'], read: ['read from the GPU', 'GPU에서 읽기'],
    mirror: ['a CPU copy', 'CPU 복사본'],
    pressure: ['pressure (the hull)', '압력 (선체)'], imprint: ['imprint (Table 1)', '자국 (표 1)'],
  };

  // Units as a physics student writes them.
  const UNITS = {
    'N s': ['N·s', 'N·s'], 'kg/m^3': ['kg/m³', 'kg/m³'], 'kg m/s': ['kg·m/s', 'kg·m/s'], deg: ['°', '°'],
    cells: ['cells', '칸'], 'cells/step': ['cells/step', '칸/스텝'], vertices: ['vertices', '꼭짓점'],
    steps: ['steps', '스텝'], m: ['m', 'm'], s: ['s', 's'], 'm/s': ['m/s', 'm/s'],
  };

  // The backend's reason (the core's words) in Korean, by what it says.
  const REASONS_KO = [
    [/software rasteriser/, 'CPU: 자동 — 소프트웨어 렌더러에서는 CPU가 물을 더 빨리 계산합니다'],
    [/^cpu: asked for/, 'CPU: 직접 고름'],
    [/no WebGL2/, 'CPU: WebGL2 컨텍스트가 없습니다'],
    [/no GPU path/, 'CPU: 이 빌드에는 GPU 경로가 없습니다'],
    [/^cpu: .*no float render targets/, 'CPU: 실수 렌더 타깃이 없습니다'],
    [/^gpu \(half float\)/, 'GPU (반정밀도): 32비트 실수 렌더 타깃이 없습니다'],
    [/^gpu/, 'GPU: 32비트 실수 렌더 타깃으로 계산합니다'],
  ];

  function forLang(lang) {
    const ko_ = lang === 'ko';
    const t = Object.assign({}, ko_ ? ko : en);
    const pick = (pair) => pair[ko_ ? 1 : 0];
    t.lang = ko_ ? 'ko' : 'en';
    t.label = (spec) => (PARAMS[spec.name] ? PARAMS[spec.name][ko_ ? 1 : 0] : spec.name);
    t.help = (spec) => (ko_ ? (PARAMS[spec.name] && PARAMS[spec.name][2]) || '' : spec.help || '');
    t.choice = (value) => (CHOICES[value] ? pick(CHOICES[value]) : String(value));
    t.unit = (unit) => (unit ? (UNITS[unit] ? pick(UNITS[unit]) : unit) : '');
    t.reason = (text) => {
      if (!ko_) return text;
      for (const [pattern, words] of REASONS_KO) if (pattern.test(text || '')) return words;
      return '';
    };
    return t;
  }

  global.SumyeonPanelText = { for: forLang, en, ko };
})(typeof window !== 'undefined' ? window : globalThis);
