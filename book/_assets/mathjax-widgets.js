// The ipywidgets HTML manager (1.0.x) typesets widget labels with the MathJax 2 call
// MathJax.Hub.Queue(["Typeset", MathJax.Hub, element]); the book serves MathJax 3, which has
// no Hub. This file is the MathJax 3 configuration of every page: it keeps that one call
// working by typesetting the element with MathJax 3 once MathJax is ready.
(function () {
  var pending = [];
  function hub() {
    return {
      Queue: function (job) {
        var element = job && job[2];
        var mj = window.MathJax;
        if (!element) return;
        if (mj && mj.typesetPromise && mj.startup && mj.startup.promise) {
          mj.startup.promise.then(function () { return mj.typesetPromise([element]); });
        } else {
          pending.push(element);
        }
      }
    };
  }
  // MathJax 3 replaces the configuration object window.MathJax by its own global when it loads
  // and runs startup.ready() later; the setter gives each new global the shim at once.
  var current = {
    startup: {
      ready: function () {
        window.MathJax.startup.defaultReady();
        window.MathJax.startup.promise.then(function () {
          if (pending.length) return window.MathJax.typesetPromise(pending.splice(0));
        });
      }
    },
    Hub: hub()
  };
  Object.defineProperty(window, "MathJax", {
    configurable: true,
    get: function () { return current; },
    set: function (value) {
      if (value && typeof value === "object" && !value.Hub) value.Hub = hub();
      current = value;
    }
  });
})();
