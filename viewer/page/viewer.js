// The viewer page (viewer/viewer.h): reads the data scripts of viewer/viewer_layout.h, each
// loaded by a <script> tag when it is first shown (a page opened from file:// cannot fetch),
// and draws the dataset's own PNGs under the tracks. The address holds the state
// (#scene=00003&future=2&frame=5&layer=mask&tracks=moving&mode=side ...), so a link opens a
// scene as it was shown. For tests and for people, the page records what it did on its
// elements: body[data-view], #stage[data-ready, data-shown-ms, ...] and on every panel's track
// canvas the drawn heads (data-heads: [point, x px, y px, visible] at the shown frame).
// data-shown-ms is the time from asking for a scene to its pictures and tracks being drawn.
(function () {
  'use strict';
  var started = performance.now();  // the page's script begins: the document is read and parsed
  var $ = function (id) { return document.getElementById(id); };

  // ---- data scripts, loaded on demand: each calls one of the functions below
  var waiting = {};  // kind:key -> resolve
  var loads = {};    // kind:key -> Promise of the script's value
  function load(kind, key, src) {
    var k = kind + ':' + key;
    if (loads[k]) return loads[k];
    loads[k] = new Promise(function (resolve, reject) {
      waiting[k] = resolve;
      var s = document.createElement('script');
      s.src = src;
      s.dataset.kind = kind;
      s.dataset.key = key;
      var fail = function (why) {
        delete loads[k];
        delete waiting[k];
        s.remove();
        reject(new Error(why));
      };
      s.onerror = function () { fail('cannot load ' + src); };
      s.onload = function () { if (waiting[k]) fail(src + ' holds no ' + kind + ' ' + key); };
      document.head.appendChild(s);
    });
    return loads[k];
  }
  function settle(kind, key, value) {
    var k = kind + ':' + key;
    if (waiting[k]) {
      waiting[k](value);
      delete waiting[k];
    }
  }
  window.ftViewer = {
    index: function (d) { settle('index', '', d); },
    page: function (d) { settle('page', String(d.page), d); },
    scene: function (d) { settle('scene', d.id, d); },
    future: function (d) { settle('future', d.scene + '/' + d.future, d); }
  };

  // ---- decoding (viewer/track_codec.h)
  function bytesOf(b64) {
    var s = atob(b64), a = new Uint8Array(s.length);
    for (var i = 0; i < s.length; ++i) a[i] = s.charCodeAt(i);
    return a;
  }
  function tracksOf(b64, shift) {
    var b = bytesOf(b64), v = new DataView(b.buffer), n = b.length / 2;
    var out = new Float32Array(n), step = Math.pow(2, -shift);
    for (var i = 0; i < n; ++i) out[i] = v.getInt16(2 * i, true) * step;
    return out;
  }
  function bit(bits, i) { return (bits[i >> 3] >> (i & 7)) & 1; }

  // ---- pictures: the dataset's PNGs through <img>, cached
  var pictures = new Map();
  function picture(url) {
    var p = pictures.get(url);
    if (!p) {
      p = new Promise(function (resolve, reject) {
        var img = new Image();
        img.onload = function () { resolve(img); };
        img.onerror = function () { pictures.delete(url); reject(new Error('cannot load ' + url)); };
        img.src = url;
      });
      pictures.set(url, p);
      if (pictures.size > 600) pictures.delete(pictures.keys().next().value);
    }
    return p;
  }

  // ---- colours: time blue -> purple -> pink (as the leaderboard), ids for the masks
  function timeColour(s) {
    var a = s < 0.5 ? [40, 80, 230] : [140, 40, 200], b = s < 0.5 ? [140, 40, 200] : [255, 105, 180];
    var u = s < 0.5 ? s * 2 : (s - 0.5) * 2;
    return 'rgb(' + [0, 1, 2].map(function (c) { return Math.round(a[c] + (b[c] - a[c]) * u); }) + ')';
  }
  function idColour(id) {
    if (id === 0) return [70, 70, 78];
    var h = (id * 0.381966) % 1, s = 0.7, l = 0.58;  // golden-angle hues
    var f = function (n) {
      var k = (n + h * 12) % 12;
      return l - s * Math.min(l, 1 - l) * Math.max(-1, Math.min(k - 3, 9 - k, 1));
    };
    return [f(0), f(8), f(4)].map(function (v) { return Math.round(v * 255); });
  }
  (function idFilter() {  // grey value id -> idColour(id): a discrete table of 256 entries
    var funcs = document.querySelectorAll('#id-colours feComponentTransfer > *');
    for (var c = 0; c < 3; ++c) {
      var values = [];
      for (var id = 0; id < 256; ++id) values.push((idColour(id)[c] / 255).toFixed(4));
      funcs[c].setAttribute('tableValues', values.join(' '));
    }
  })();
  function css(rgb) { return 'rgb(' + rgb.join(',') + ')'; }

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

  function fmt(v) {
    if (typeof v === 'number') {
      if (Number.isInteger(v)) return String(v);
      return Math.abs(v) >= 1000 || Math.abs(v) < 0.001 ? v.toPrecision(4) : String(+v.toFixed(3));
    }
    if (Array.isArray(v)) return '[' + v.map(fmt).join(', ') + ']';
    if (v && typeof v === 'object') {
      return Object.keys(v).map(function (k) { return k + ' ' + fmt(v[k]); }).join(', ');
    }
    return String(v);
  }
  function table(heads, rows, cls) {
    var t = document.createElement('table');
    t.className = 'params' + (cls ? ' ' + cls : '');
    var tr = t.createTHead().insertRow();
    heads.forEach(function (h) {
      var th = document.createElement('th');
      th.textContent = h;
      tr.appendChild(th);
    });
    var body = t.createTBody();
    rows.forEach(function (r) {
      var row = body.insertRow();
      r.forEach(function (c) {
        var td = row.insertCell();
        if (c instanceof Node) td.appendChild(c); else td.textContent = fmt(c);
        if (typeof c === 'number' && cls !== 'pairs') td.className = 'num';
      });
    });
    return t;
  }
  function swatch(rgb, title) {
    var s = document.createElement('span');
    s.className = 'swatch';
    s.style.background = css(rgb);
    s.title = title;
    return s;
  }
  function heading(text) {
    var h = document.createElement('h3');
    h.textContent = text;
    return h;
  }
  function buildParams() {
    var p = $('params'), j = scene.scene;
    p.textContent = '';
    p.appendChild(heading('Scene ' + scene.id));
    var rows = [['index', scene.index], ['seed', j.seed], ['preset', j.preset],
                ['placement attempt', j.placement_attempt], ['gravity (m/s²)', j.gravity],
                ['floor', j.floor], ['velocity law (m/s)', j.velocity], ['timing', j.timing],
                ['camera', j.camera.position ? 'at ' + fmt(j.camera.position) + ', looking at ' +
                  fmt(j.camera.look_at) + ', ' + j.camera.focal_length_mm + ' mm / ' +
                  j.camera.sensor_width_mm + ' mm, ' + j.camera.width + ' x ' + j.camera.height +
                  ' px' : fmt(j.camera)]];
    (j.lights || []).forEach(function (l) {
      rows.push(['light ' + l.name, 'at ' + fmt(l.position) + ', intensity ' + fmt(l.intensity)]);
    });
    p.appendChild(table(['', ''], rows, 'pairs'));
    p.appendChild(heading('Objects (scene.json)'));
    p.appendChild(table(['id', 'mask', 'colour', 'shape', 'size', 'material', 'friction',
                         'restitution', 'density', 'mass (kg)', 'position (m)', 'rotation wxyz'],
      j.objects.map(function (o) {
        return [o.instance_id, swatch(idColour(o.instance_id), 'colour in the masks'),
                (function () {
                  var c = document.createElement('span');
                  c.appendChild(swatch(o.color_rgb.map(function (v) { return Math.round(v * 255); }),
                                       o.color_name));
                  c.appendChild(document.createTextNode(o.color_name));
                  return c;
                })(), o.mesh ? o.shape + ' ' + o.mesh.name : o.shape,
                o.size_label + ' (' + fmt(o.scale) + ')', o.material.name, o.material.friction,
                o.material.restitution, o.material.density, o.mass, o.position, o.rotation_wxyz];
      }), 'objects'));
    p.appendChild(heading('Futures: initial velocities (m/s)'));
    var futureRows = [];
    (j.futures || []).forEach(function (fu) {
      futureRows.push([fu.index, fu.seed, fu.attempt].concat(
        fu.initial_velocities.map(function (v) { return v; })));
    });
    var heads = ['future', 'seed', 'attempt'];
    j.objects.forEach(function (o) { heads.push('#' + o.instance_id); });
    var ft = table(heads, futureRows, 'futures');
    p.appendChild(ft);
  }

  // ---- drawing
  function panelsFor(futures) {
    var stage = $('stage');
    var key = S.mode + ':' + futures.join(',');
    if (stage.dataset.panels === key) return stage.querySelectorAll('.panel');
    stage.textContent = '';
    stage.dataset.panels = key;
    var W = index.width, H = index.height;
    var target = S.mode === 'one' ? 512 : 256;
    var scale = Math.min(target / W, target / H);
    futures.forEach(function (f) {
      var panel = document.createElement('div');
      panel.className = 'panel';
      panel.dataset.future = String(f);
      var pic = document.createElement('div');
      pic.className = 'pic';
      ['base', 'tracks'].forEach(function (c) {
        var canvas = document.createElement('canvas');
        canvas.className = c;
        canvas.width = Math.round(W * scale);
        canvas.height = Math.round(H * scale);
        pic.appendChild(canvas);
      });
      panel.appendChild(pic);
      var cap = document.createElement('div');
      cap.className = 'caption';
      if (S.mode === 'side') {
        var a = document.createElement('a');
        a.textContent = 'future ' + f;
        a.title = 'show this future alone';
        a.dataset.future = String(f);
        cap.appendChild(a);
      } else {
        cap.textContent = 'future ' + f;
      }
      panel.appendChild(cap);
      stage.appendChild(panel);
    });
    return stage.querySelectorAll('.panel');
  }

  // the picture under the tracks: [url, source rectangle's top row]
  function basePicture(u, t) {
    var H = index.height;
    if (S.layer === 'mask') return [u.mask ? u.mask[t] : scene.mask, 0];
    if (S.layer === 'depth' && u.depth) return [u.depth.image, t * H];
    if (S.layer === 'flow' && u.flow) return [u.flow.image, t * H];
    return [u.rgb ? u.rgb[t] : scene.image, 0];
  }
  function drawBase(canvas, u, t) {
    var pic = basePicture(u, t);
    return picture(pic[0]).then(function (img) {
      var ctx = canvas.getContext('2d');
      ctx.save();
      ctx.clearRect(0, 0, canvas.width, canvas.height);
      var ids = S.layer === 'mask';
      ctx.imageSmoothingEnabled = !ids;
      if (ids) ctx.filter = 'url(#id-colours)';
      ctx.drawImage(img, 0, pic[1], index.width, index.height, 0, 0, canvas.width, canvas.height);
      ctx.restore();
    });
  }
  function selectedPoints(u) {
    var G = index.grid, out = [];
    if (S.tracks === 'none') return out;
    for (var gy = 0; gy < G; gy += S.stride) {
      for (var gx = 0; gx < G; gx += S.stride) {
        var p = gy * G + gx;
        if (S.tracks === 'moving' && !bit(u.moving, p)) continue;
        if (S.tracks === 'object' && scene.queryObjects[p] !== S.object) continue;
        out.push(p);
      }
    }
    return out;
  }
  function drawTracks(canvas, u, t) {
    var ctx = canvas.getContext('2d', {willReadFrequently: true});
    var G = index.grid, P = G * G, T = index.frames, s = canvas.width / index.width;
    var xy = u.tracks, points = selectedPoints(u);
    var X = function (k, p) { return xy[(k * P + p) * 2] * s; };
    var Y = function (k, p) { return xy[(k * P + p) * 2 + 1] * s; };
    var V = function (k, p) { return bit(u.visible, k * P + p); };
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.lineCap = 'round';
    ctx.lineWidth = 1.5;
    if (S.trail) {
      // one path per step and visibility: a segment is faint where an end is hidden
      for (var k = 1; k <= t; ++k) {
        ctx.strokeStyle = timeColour((k - 1) / Math.max(1, T - 2));
        for (var pass = 0; pass < 2; ++pass) {
          ctx.globalAlpha = pass === 0 ? 0.25 : 0.95;
          ctx.beginPath();
          points.forEach(function (p) {
            var both = V(k - 1, p) === 1 && V(k, p) === 1;
            if (both !== (pass === 1)) return;
            ctx.moveTo(X(k - 1, p), Y(k - 1, p));
            ctx.lineTo(X(k, p), Y(k, p));
          });
          ctx.stroke();
        }
      }
    }
    // the heads at frame t: filled where visible, a ring where not
    ctx.globalAlpha = 1;
    var heads = [], colour = timeColour(t / Math.max(1, T - 1));
    points.forEach(function (p) {
      var v = V(t, p), x = X(t, p), y = Y(t, p);
      heads.push([p, +(x / s).toFixed(4), +(y / s).toFixed(4), v]);
      ctx.beginPath();
      ctx.arc(x, y, v ? 2.6 : 2.2, 0, 2 * Math.PI);
      if (v) {
        ctx.fillStyle = colour;
        ctx.fill();
      } else {
        ctx.strokeStyle = 'rgba(255,255,255,0.8)';
        ctx.lineWidth = 1;
        ctx.stroke();
      }
    });
    // collisions at this frame and the two after: a ring at the contact, fading
    (u.collisions || []).forEach(function (c) {
      var age = t - c.frame;
      if (age < 0 || age > 2 || !c.image_position) return;
      ctx.globalAlpha = 1 - age / 3;
      ctx.strokeStyle = '#ffb000';
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(c.image_position[0] * s, c.image_position[1] * s, (5 + 3 * age) * Math.sqrt(s),
              0, 2 * Math.PI);
      ctx.stroke();
    });
    ctx.globalAlpha = 1;
    canvas.dataset.heads = JSON.stringify(heads);
    canvas.dataset.points = String(points.length);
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

  function legend(u) {
    if (S.layer === 'depth' && u.depth) {
      return 'Depth (distance from the camera): bright ' + fmt(u.depth.near) + ' m to dark ' +
        fmt(u.depth.far) + ' m, linear in 1 / depth; black: nothing hit.';
    }
    if (S.layer === 'flow' && u.flow) {
      return 'Forward flow (frame t to t + 1): hue = direction, saturation = magnitude, ' +
        'saturated at ' + fmt(u.flow.max) + ' px; white = still.';
    }
    if (S.layer === 'mask') return 'Instance masks: each id its colour (the objects\' "mask" column); dark: the floor.';
    return 'Tracks coloured by time, blue (frame 0) → purple → pink (frame ' + (index.frames - 1) +
      '); a ring: the point is hidden at this frame. Positions to ' + index.track_step + ' px.';
  }

  function timeline(shown) {
    var box = $('timeline'), T = index.frames;
    box.textContent = '';
    var pos = function (k) { return (T > 1 ? k / (T - 1) * 100 : 0) + '%'; };
    shown.forEach(function (u) {
      var line = document.createElement('div');
      line.className = 'line';
      var name = document.createElement('span');
      name.textContent = 'f' + u.future;
      line.appendChild(name);
      var row = document.createElement('div');
      row.className = 'track';
      row.dataset.future = String(u.future);
      line.appendChild(row);
      (u.collisions || []).forEach(function (c) {
        var i = document.createElement('i');
        i.style.left = pos(c.frame);
        i.className = c.instances[0] === 0 ? 'floor' : '';
        i.dataset.frame = String(c.frame);
        i.title = 'future ' + u.future + ', frame ' + c.frame + ' (t = ' + fmt(c.time) + ' s): ' +
          objectName(c.instances[0]) + ' – ' + objectName(c.instances[1]) + ', impulse ' +
          fmt(c.impulse) + ' N s';
        row.appendChild(i);
      });
      var now = document.createElement('b');
      now.style.left = pos(S.frame);
      row.appendChild(now);
      box.appendChild(line);
    });
    // the collisions of the one future shown, as a table
    var list = $('collisions');
    list.textContent = '';
    if (S.mode !== 'one' || !shown[0] || !shown[0].collisions) return;
    var cs = shown[0].collisions;
    list.appendChild(heading('Collisions of future ' + shown[0].future + ' (events.json): ' + cs.length));
    var t = table(['frame', 'time (s)', 'instances', 'impulse (N s)', 'image position (px)',
                   'position (m)', 'normal'],
      cs.map(function (c) {
        return [c.frame, c.time, objectName(c.instances[0]) + ' – ' + objectName(c.instances[1]),
                c.impulse, c.image_position === null ? 'behind the camera' : c.image_position,
                c.position, c.normal];
      }));
    Array.prototype.forEach.call(t.tBodies[0].rows, function (r, k) {
      r.dataset.frame = String(cs[k].frame);
      if (S.frame >= cs[k].frame && S.frame <= cs[k].frame + 2) r.className = 'now';
    });
    list.appendChild(t);
  }

  // draws the shown futures at the current frame; marks #stage ready when every picture is in
  function draw() {
    clampState();
    writeAddress();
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
    if (playing) clearInterval(playing);
    playing = null;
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
})();
