// The scene's details beside and below the pictures: scene.json's parameters as tables,
// the legend of the shown picture, the collisions on the timeline and as a table.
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
    '); a ring: the point is hidden at this frame. Positions to 1/' + Math.round(1 / index.track_step) + ' px.';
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
