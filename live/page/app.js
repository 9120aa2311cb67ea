// ctl preview's page: the frame the scrubber is on (the traced frame when there is one,
// else the wire frame), play/pause at the scene's fps, the plan view, the shot list and
// the diagnostics. The server pushes the build's state on each change (/events).
'use strict';
(function () {
  const $ = (id) => document.getElementById(id);
  const frameImg = $('frame'), scrub = $('scrub'), label = $('label'), kind = $('kind');
  const play = $('play'), planImg = $('plan');
  // What tests read: the state, the frame asked for and the frame whose picture is shown.
  const preview = (window.ctlPreview = { state: null, frame: null, shownFrame: null, updates: 0 });
  let timer = null;

  function frames() { return (preview.state && preview.state.frames) || []; }

  function show(frame) {
    const s = preview.state;
    if (!s || !frames().length) return;
    preview.frame = frame;
    scrub.value = String(frames().indexOf(frame));
    label.textContent = 'frame ' + frame;
    const traced = s.traced.includes(frame);
    kind.textContent = traced ? 'ray traced' : 'wire frame';
    // The URL changes with each build and each traced frame, so the browser fetches anew.
    const src = '/frame/' + frame + '?g=' + s.generation + (traced ? 't' : 'w');
    if (frameImg.getAttribute('src') !== src) {
      frameImg.dataset.loading = String(frame);
      frameImg.src = src;
    }
    for (const li of $('shots').children)
      li.classList.toggle('current', frame >= +li.dataset.first && frame <= +li.dataset.last);
  }

  frameImg.addEventListener('load', () => {
    preview.shownFrame = Number(frameImg.dataset.loading);
    frameImg.dataset.frame = frameImg.dataset.loading;
  });

  scrub.addEventListener('input', () => show(frames()[Number(scrub.value)]));

  function stop() {
    clearInterval(timer);
    timer = null;
    play.textContent = '▶';
    play.setAttribute('aria-label', 'play');
  }
  play.addEventListener('click', () => {
    if (timer) return stop();
    const fps = (preview.state && preview.state.fps) || 25;
    timer = setInterval(() => {
      const f = frames();
      if (!f.length) return;
      const next = (f.indexOf(preview.frame) + 1) % f.length;
      show(f[next]);
    }, 1000 / fps);
    play.textContent = '⏸';
    play.setAttribute('aria-label', 'pause');
  });

  function update(s) {
    preview.state = s;
    preview.updates++;
    document.title = (s.title || 'ctl preview') + ' — ctl preview';
    $('title').textContent = s.title || 'ctl preview';
    const status = $('status');
    if (!s.ok) {
      status.textContent = s.errors + ' error' + (s.errors === 1 ? '' : 's') + ' (build ' + s.generation + ')';
      status.className = 'status error';
    } else if (s.tracing) {
      status.textContent = 'tracing ' + s.traced.length + '/' + s.frames.length + ' (build ' + s.generation + ')';
      status.className = 'status busy';
    } else {
      status.textContent = 'up to date (build ' + s.generation + ', ' + s.seconds.toFixed(2) + ' s)';
      status.className = 'status ok';
    }
    const diag = [s.diagnostics, s.renderError, s.planError].filter(Boolean).join('\n');
    $('diagnostics').textContent = diag || 'no diagnostics';
    const shots = $('shots');
    shots.textContent = '';
    for (const shot of s.shots) {
      const li = document.createElement('li');
      li.textContent = shot.camera + ': frames ' + shot.first + '..' + shot.last;
      li.dataset.first = shot.first;
      li.dataset.last = shot.last;
      li.addEventListener('click', () => show(frames().find((f) => f >= shot.first) ?? shot.first));
      shots.appendChild(li);
    }
    if (!s.shots.length) shots.innerHTML = '<li>one shot: the whole scene</li>';
    scrub.max = String(Math.max(0, frames().length - 1));
    scrub.min = '0';
    planImg.hidden = !s.plan;
    $('noplan').hidden = s.plan;
    if (s.plan) planImg.src = '/plan.png?g=' + s.generation;
    const f = frames();
    show(f.includes(preview.frame) ? preview.frame : f[0]);
  }

  fetch('/state').then((r) => r.json()).then(update);
  const events = new EventSource('/events');
  events.onmessage = (e) => update(JSON.parse(e.data));
  events.onerror = () => {
    $('status').textContent = 'disconnected: is ctl preview still running?';
    $('status').className = 'status error';
  };
})();
