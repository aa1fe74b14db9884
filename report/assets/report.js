(function () {
  var query = new URLSearchParams(location.search);
  function setSplit(slider, v) {
    v = Math.max(0, Math.min(100, Number(v) || 0));
    slider.querySelector('img.top').style.clipPath = 'inset(0 ' + (100 - v) + '% 0 0)';
    slider.querySelector('.handle').style.left = v + '%';
    slider.querySelector('input').value = v;
    slider.dataset.split = String(v);
  }
  document.querySelectorAll('.slider').forEach(function (slider) {
    var stage = slider.querySelector('.stage');
    var input = slider.querySelector('input');
    var dragging = false;
    function follow(e) {
      var r = stage.getBoundingClientRect();
      if (r.width > 0) setSplit(slider, (e.clientX - r.left) / r.width * 100);
    }
    input.addEventListener('input', function () { setSplit(slider, input.value); });
    stage.addEventListener('pointerdown', function (e) {
      dragging = true;
      stage.setPointerCapture(e.pointerId);
      follow(e);
    });
    stage.addEventListener('pointermove', function (e) { if (dragging) follow(e); });
    stage.addEventListener('pointerup', function () { dragging = false; });
    setSplit(slider, query.has('split') ? query.get('split') : 50);
  });
  function flip(f) {
    var showB = f.dataset.showing === 'a';
    f.dataset.showing = showB ? 'b' : 'a';
    f.querySelector('img.a').hidden = showB;
    f.querySelector('img.b').hidden = !showB;
    f.querySelector('.showing').textContent = showB ? f.dataset.labelB : f.dataset.labelA;
  }
  document.querySelectorAll('.flip').forEach(function (f) {
    var stage = f.querySelector('.stage');
    stage.addEventListener('click', function () { flip(f); });
    stage.addEventListener('keydown', function (e) {
      if (e.key === ' ' || e.key === 'Enter') { e.preventDefault(); flip(f); }
    });
    if (query.has('flip')) flip(f);
  });
  document.querySelectorAll('button.copy').forEach(function (b) {
    b.addEventListener('click', function () {
      var text = b.parentNode.querySelector('pre').textContent;
      var done = function () { b.textContent = 'copied'; };
      if (navigator.clipboard) {
        navigator.clipboard.writeText(text).then(done, function () {});
      } else {
        var range = document.createRange();
        range.selectNodeContents(b.parentNode.querySelector('pre'));
        getSelection().removeAllRanges();
        getSelection().addRange(range);
      }
    });
  });
  // How many pictures the browser could not decode: a test hook, and a hint in devtools.
  window.addEventListener('load', function () {
    var broken = 0;
    document.querySelectorAll('img').forEach(function (img) {
      if (!img.complete || img.naturalWidth === 0) broken++;
    });
    document.documentElement.dataset.brokenImages = String(broken);
  });
  document.documentElement.dataset.scripts = 'ran';
})();
