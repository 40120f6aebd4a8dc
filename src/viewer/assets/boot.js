// The page's first words, before (and whatever becomes of) the module script: what the page waits
// for, said in the status line from the start, and in plain words after a few seconds. viewer.js
// says each stage through window.baxterBoot.waiting(what, hint); an error before the page is
// ready is shown too. A classic script: it runs even when a module (viewer.js, three.js) cannot
// load or WebGL cannot start.
(function () {
  'use strict';
  var SAY_AFTER_MS = 3000;
  var state = {
    what: "the page's scripts (viewer.js and three.js)",
    hint: 'they did not load or run: reload the page, and see the browser console',
    since: Date.now(),
    failed: false,
  };
  function el() { return document.getElementById('status'); }
  function ready() { return !!(window.baxterViewer && window.baxterViewer.ready); }
  function say(text, bad) {
    var s = el();
    if (!s) return;
    s.textContent = text;
    if (bad) s.classList.add('error'); else s.classList.remove('error');
  }
  function tick() {
    if (ready() || state.failed) { clearInterval(timer); return; }
    var waited = Date.now() - state.since;
    if (waited < SAY_AFTER_MS) {
      say('loading: waiting for ' + state.what + '…', false);
    } else {
      say('still waiting for ' + state.what + ' (' + Math.round(waited / 1000) + ' s): ' + state.hint, true);
    }
  }
  var timer = setInterval(tick, 500);
  window.baxterBoot = {
    // A new stage: `what` the page waits for, `hint` what to do if it never comes.
    waiting: function (what, hint) {
      state.what = what;
      state.hint = hint || 'is the server still running? See its log and the browser console';
      state.since = Date.now();
      tick();
    },
    // The page gave up (viewer.js has said why): stop talking over it.
    failed: function () { state.failed = true; },
    state: function () { return { what: state.what, since: state.since, failed: state.failed }; },
  };
  function fail(message) {
    if (ready() || state.failed) return;
    state.failed = true;
    say('the viewer could not start while waiting for ' + state.what + ': ' + message, true);
  }
  window.addEventListener('error', function (e) {
    // A script that failed to load is an error event on its element, not on window.
    var target = e.target && e.target.src ? ' (' + e.target.src + ')' : '';
    fail((e.message || 'a script failed to load') + target);
  }, true);
  window.addEventListener('unhandledrejection', function (e) {
    fail(String((e.reason && e.reason.message) || e.reason));
  });
  document.addEventListener('DOMContentLoaded', tick);
})();
