// What the viewer page reads (viewer/viewer_layout.h): the data scripts, each loaded by a
// <script> tag the first time it is needed (a page opened from file:// cannot fetch), their
// arrays decoded (viewer/track_codec.h), and the dataset's PNGs through cached <img>s.
// The page's script files share one scope, in the order load, draw, details, viewer
// (cmake/FtEmbedPage.cmake puts them into viewer.html).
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
