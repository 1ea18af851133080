// The viewer page (viewer/viewer.h): the scene list and a scene, its state kept in the address
// (#scene=00003&future=2&frame=5&layer=mask&tracks=moving&mode=side ...), so a link opens a
// scene as it was shown, and the controls. For tests and for people, the page records what it
// did on its elements: body[data-view], #stage[data-ready, data-shown-ms, ...] and on every
// panel's track canvas the drawn heads (data-heads: [point, x px, y px, visible] at the shown
// frame). data-shown-ms is the time from asking for a scene to its pictures and tracks drawn.
// ---- state, kept in the address
var index = null;   // index.js
var scene = null;   // the open scene's script, decoded
var S = {page: 0, scene: '', mode: 'one', future: 0, side: 0, frame: 0, layer: 'rgb',
         tracks: 'all', object: 1, stride: 0, trail: 1};
var kSide = 8;      // futures per page side by side
var playing = null;
var opened = 0;     // performance.now() when the scene was asked for
var drawToken = 0;

function readAddress() {
  var q = new URLSearchParams(location.hash.slice(1));
  var int = function (k, d) { var v = parseInt(q.get(k), 10); return isFinite(v) ? v : d; };
  S.page = int('page', 0);
  S.scene = q.get('scene') || '';
  S.mode = q.get('mode') === 'side' ? 'side' : 'one';
  S.future = int('future', 0);
  S.side = int('side', 0);
  S.frame = int('frame', 0);
  S.layer = q.get('layer') || 'rgb';
  S.tracks = q.get('tracks') || 'all';
  S.object = int('object', 1);
  S.stride = int('stride', 0);
  S.trail = int('trail', 1);
}
function writeAddress() {
  var q = S.scene === '' ? 'page=' + S.page
    : ['scene=' + encodeURIComponent(S.scene), 'mode=' + S.mode, 'future=' + S.future,
       'side=' + S.side, 'frame=' + S.frame, 'layer=' + S.layer, 'tracks=' + S.tracks,
       'object=' + S.object, 'stride=' + S.stride, 'trail=' + S.trail].join('&');
  history.replaceState(null, '', '#' + q);
}
function fail(message) {
  $('error').textContent = message;
  $('error').hidden = false;
  document.body.dataset.error = message;
}

// ---- the scene list
function showList() {
  stop();
  $('scene').hidden = true;
  $('list').hidden = false;
  document.body.dataset.view = 'list';
  var pages = index.pages.length;
  S.page = Math.max(0, Math.min(S.page, pages - 1));
  $('list').dataset.ready = '0';
  $('list-where').textContent = pages === 0 ? 'no scenes'
    : 'page ' + (S.page + 1) + ' of ' + pages + ' (' + index.scenes + ' scenes)';
  $('list-prev').disabled = S.page <= 0;
  $('list-next').disabled = S.page >= pages - 1;
  if (pages === 0) return;
  var asked = S.page;
  load('page', String(asked), index.pages[asked]).then(function (page) {
    if (S.scene !== '' || asked !== S.page) return;
    var box = $('thumbs');
    box.textContent = '';
    page.scenes.forEach(function (s) {
      var a = document.createElement('a');
      a.href = '#scene=' + encodeURIComponent(s.id);
      a.dataset.scene = s.id;
      var img = document.createElement('img');
      img.loading = 'lazy';
      img.width = index.width;
      img.height = index.height;
      img.alt = 'scene ' + s.id + ', frame 0';
      img.src = s.thumb;
      a.appendChild(img);
      a.appendChild(document.createTextNode('scene ' + s.id + ' · ' + s.objects + ' objects'));
      box.appendChild(a);
    });
    $('list').dataset.page = String(asked);
    $('list').dataset.ready = '1';
  }).catch(function (e) { fail(e.message); });
}

// ---- a scene
function sceneScript(id) { return 'data/scenes/' + encodeURIComponent(id) + '.js'; }
function openScene() {
  stop();
  $('list').hidden = true;
  $('scene').hidden = false;
  document.body.dataset.view = 'scene';
  if (scene && scene.id === S.scene) return draw();
  opened = performance.now();
  var stage = $('stage');
  stage.dataset.ready = '0';
  delete stage.dataset.shownMs;
  var id = S.scene;
  return load('scene', id, sceneScript(id)).then(function (d) {
    if (S.scene !== id) return;
    d.queryObjects = bytesOf(d.query_objects);
    d.decoded = {};
    scene = d;
    buildScene();
    return draw();
  }, function () {
    fail('scene ' + id + ' is not in this viewer (written for ' + index.scenes +
         ' scenes of split ' + index.split + '; run generate-dataset view again after ' +
         'the dataset grew)');
  });
}
function future(f) {
  if (scene.decoded[f]) return Promise.resolve(scene.decoded[f]);
  var s = scene;
  return load('future', s.id + '/' + f, s.futures[f]).then(function (d) {
    var u = {future: f, tracks: tracksOf(d.tracks, d.shift), visible: bytesOf(d.visible),
             moving: bytesOf(d.moving), rgb: d.rgb, mask: d.mask, depth: d.depth, flow: d.flow,
             collisions: d.collisions};
    s.decoded[f] = u;
    return u;
  });
}
function objectName(id) {
  if (id === 0) return 'floor';
  var o = scene.scene.objects[id - 1];
  if (!o) return 'object ' + id;
  return '#' + id + ' ' + o.color_name + ' ' + (o.mesh ? o.mesh.name : o.shape);
}
function shownFutures() {
  var F = index.futures;
  if (S.mode === 'one') return [S.future];
  var out = [];
  for (var f = S.side * kSide; f < Math.min(F, (S.side + 1) * kSide); ++f) out.push(f);
  return out;
}
function clampState() {
  var F = index.futures, T = index.frames;
  S.future = Math.max(0, Math.min(S.future, F - 1));
  S.side = Math.max(0, Math.min(S.side, Math.ceil(F / kSide) - 1));
  S.frame = Math.max(0, Math.min(S.frame, T - 1));
  if (S.layer === 'depth' && !has('depth')) S.layer = 'rgb';
  if (S.layer === 'flow' && !has('flow')) S.layer = 'rgb';
  if (['rgb', 'mask', 'depth', 'flow'].indexOf(S.layer) < 0) S.layer = 'rgb';
  if (['all', 'moving', 'object', 'none'].indexOf(S.tracks) < 0) S.tracks = 'all';
  if (S.stride < 1) S.stride = Math.max(1, Math.ceil(index.grid / 32));
}
function has(output) { return index.outputs.indexOf(output) >= 0; }

// the scene's controls and parameters, once per scene
function buildScene() {
  clampState();
  $('scene-title').textContent = 'scene ' + scene.id + ' (' + scene.objects + ' objects)';
  var link = function (a, id) {
    a.setAttribute('aria-disabled', id ? 'false' : 'true');
    a.href = id ? '#scene=' + encodeURIComponent(id) : '#';
  };
  link($('scene-prev'), scene.previous);
  link($('scene-next'), scene.next);
  $('back').href = '#page=' + Math.floor(scene.position / index.page_size);
  // futures
  var F = index.futures;
  $('future').max = F - 1;
  $('future-count').textContent = 'of ' + F;
  var strip = $('future-buttons');
  strip.textContent = '';
  strip.hidden = F > 64;
  if (F <= 64) {
    for (var f = 0; f < F; ++f) {
      var b = document.createElement('button');
      b.type = 'button';
      b.dataset.future = String(f);
      b.textContent = String(f);
      strip.appendChild(b);
    }
  }
  // layers
  document.querySelectorAll('#layers button').forEach(function (b) {
    var l = b.dataset.layer;
    b.disabled = (l === 'depth' || l === 'flow') && !has(l);
    if (b.disabled) b.title = 'the split has no ' + l + ' (generate-dataset --outputs ' + l + ')';
  });
  // objects to draw one of
  var sel = $('object');
  sel.textContent = '';
  for (var id = 0; id <= scene.objects; ++id) {
    var o = document.createElement('option');
    o.value = String(id);
    o.textContent = objectName(id);
    sel.appendChild(o);
  }
  var stride = $('stride');
  stride.textContent = '';
  [1, 2, 4, 8].forEach(function (s) {
    if (s > index.grid) return;
    var o = document.createElement('option');
    o.value = String(s);
    o.textContent = s === 1 ? 'all' : s === 2 ? 'every 2nd' : 'every ' + s + 'th';
    stride.appendChild(o);
  });
  $('frame').max = index.frames - 1;
  var notes = [];
  if (index.frames_kept !== 'all') {
    notes.push('Frames not kept (--frames ' + index.frames_kept + '): frame 0 (image.png, ' +
               'mask.png) is shown under every frame\'s tracks.');
  }
  if (!has('events')) {
    notes.push('This split records no collisions (generated without --outputs events): the ' +
               'timeline shows the frames only.');
  }
  $('scene-notes').textContent = notes.join(' ');
  buildParams();
}

function syncControls() {
  document.querySelectorAll('#modes button').forEach(function (b) {
    b.classList.toggle('on', b.dataset.mode === S.mode);
  });
  document.querySelectorAll('#layers button').forEach(function (b) {
    b.classList.toggle('on', b.dataset.layer === S.layer);
  });
  document.querySelectorAll('#future-buttons button').forEach(function (b) {
    b.classList.toggle('on', S.mode === 'one' && +b.dataset.future === S.future);
  });
  $('one-controls').hidden = S.mode !== 'one';
  $('side-controls').hidden = S.mode !== 'side';
  var F = index.futures;
  $('side-where').textContent = 'futures ' + S.side * kSide + '–' +
    (Math.min(F, (S.side + 1) * kSide) - 1) + ' of ' + F;
  $('future').value = S.future;
  $('frame').value = S.frame;
  $('tracks').value = S.tracks;
  $('object').value = String(S.object);
  $('object').hidden = S.tracks !== 'object';
  $('stride').value = String(S.stride);
  $('trail').checked = !!S.trail;
  var fps = index.fps;
  $('frame-label').textContent = 'frame ' + S.frame + ' / ' + (index.frames - 1) + ', t = ' +
    (S.frame / fps).toFixed(3) + ' s';
  $('play').innerHTML = playing ? '&#10074;&#10074; pause' : '&#9654; play';
}

// draws the shown futures at the current frame; marks #stage ready when every picture is in
function draw() {
  clampState();
  if (!playing) writeAddress();  // while playing, once it stops (browsers limit the rate)
  syncControls();
  var token = ++drawToken, stage = $('stage');
  var futures = shownFutures(), t = S.frame;
  var panels = panelsFor(futures);
  stage.dataset.ready = '0';
  return Promise.all(futures.map(future)).then(function (shown) {
    if (token !== drawToken) return;
    $('legend').textContent = legend(shown[0]);
    timeline(shown);
    return Promise.all(shown.map(function (u, k) {
      var canvases = panels[k].querySelectorAll('canvas');
      return drawBase(canvases[0], u, t).then(function () {
        if (token === drawToken) drawTracks(canvases[1], u, t);
      });
    })).then(function () {
      if (token !== drawToken) return;
      stage.dataset.scene = scene.id;
      stage.dataset.futures = futures.join(',');
      stage.dataset.frame = String(t);
      stage.dataset.layer = S.layer;
      stage.dataset.tracks = S.tracks;
      stage.dataset.ready = '1';
      if (!stage.dataset.shownMs) {
        // since the scene was asked for, since the page's script began and since the browser
        // began to load the page (its own start-up included)
        var now = performance.now();
        stage.dataset.shownMs = (now - opened).toFixed(1);
        stage.dataset.sinceScriptMs = (now - started).toFixed(1);
        stage.dataset.sinceLoadMs = now.toFixed(1);
      }
      if (!playing) preload(shown);
    });
  }).catch(function (e) { fail(e.message); });
}
// the other frames of the shown futures, so that playing does not wait for them
function preload(shown) {
  shown.forEach(function (u) {
    for (var k = 0; k < index.frames; ++k) picture(basePicture(u, k)[0]).catch(function () {});
  });
}

function stop() {
  if (!playing) return;
  clearInterval(playing);
  playing = null;
  writeAddress();
}
function play() {
  if (playing) {
    stop();
    syncControls();
    return;
  }
  if (S.frame >= index.frames - 1) S.frame = 0;
  var busy = false;
  playing = setInterval(function () {
    if (busy) return;  // a frame still loading: wait for it
    busy = true;
    S.frame = (S.frame + 1) % index.frames;
    draw().then(function () { busy = false; });
  }, 1000 / index.fps);
  syncControls();
}

// ---- controls
function on(id, event, fn) { $(id).addEventListener(event, fn); }
function set(change) { return function (e) { change(e); draw(); }; }
on('modes', 'click', set(function (e) {
  var b = e.target.closest('button');
  if (!b) return;
  if (b.dataset.mode === 'side' && S.mode === 'one') S.side = Math.floor(S.future / kSide);
  S.mode = b.dataset.mode;
}));
on('layers', 'click', set(function (e) {
  var b = e.target.closest('button');
  if (b && !b.disabled) S.layer = b.dataset.layer;
}));
on('future-buttons', 'click', set(function (e) {
  var b = e.target.closest('button');
  if (b) { S.future = +b.dataset.future; S.mode = 'one'; }
}));
on('stage', 'click', function (e) {
  var a = e.target.closest('a[data-future]');
  if (!a) return;
  S.future = +a.dataset.future;
  S.mode = 'one';
  draw();
});
on('future', 'change', set(function () { S.future = +$('future').value || 0; }));
on('future-prev', 'click', set(function () { S.future = Math.max(0, S.future - 1); }));
on('future-next', 'click', set(function () { S.future = S.future + 1; }));
on('side-prev', 'click', set(function () { S.side = Math.max(0, S.side - 1); }));
on('side-next', 'click', set(function () { S.side = S.side + 1; }));
on('frame', 'input', set(function () { S.frame = +$('frame').value; }));
on('tracks', 'change', set(function () { S.tracks = $('tracks').value; }));
on('object', 'change', set(function () { S.object = +$('object').value; }));
on('stride', 'change', set(function () { S.stride = +$('stride').value; }));
on('trail', 'change', set(function () { S.trail = $('trail').checked ? 1 : 0; }));
on('play', 'click', play);
on('timeline', 'click', set(function (e) {
  if (e.target.dataset.frame) S.frame = +e.target.dataset.frame;
}));
on('collisions', 'click', set(function (e) {
  var r = e.target.closest('tr[data-frame]');
  if (r) S.frame = +r.dataset.frame;
}));
on('list-prev', 'click', function () { location.hash = '#page=' + (S.page - 1); });
on('list-next', 'click', function () { location.hash = '#page=' + (S.page + 1); });
on('goto', 'change', function () {
  var v = $('goto').value.trim();
  if (/^[0-9]+$/.test(v)) location.hash = '#scene=' + ('00000' + v).slice(-Math.max(5, v.length));
});
document.addEventListener('keydown', function (e) {
  if (S.scene === '' || e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;
  if (e.key === ' ') { e.preventDefault(); play(); }
});

function route() {
  readAddress();
  $('error').hidden = true;
  if (S.scene === '') showList(); else openScene();
}
window.addEventListener('hashchange', route);

load('index', '', 'data/index.js').then(function (d) {
  index = d;
  $('split-info').textContent = 'Split ' + d.split + ' of ' + d.dataset + ': ' + d.scenes +
    ' scenes x ' + d.futures + ' futures, ' + d.frames + ' frames at ' + d.fps + ' fps, ' +
    d.width + ' x ' + d.height + ' px, ' + d.grid + ' x ' + d.grid + ' tracks, preset ' +
    d.preset + ', ' + d.engine + ', frames kept: ' + d.frames_kept + ', outputs: ' +
    d.outputs.join(', ') + '. Written by futuretracks ' + d.viewer.version + '.';
  route();
}, function () {
  fail('data/index.js is missing: this page belongs in the folder generate-dataset view wrote');
});
