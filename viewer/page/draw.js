// Drawing a future's panel: the picture under the tracks (a frame, the masks in one colour
// per instance id, the depth or flow picture) and the tracks, their heads and the collisions
// at the shown frame.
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
