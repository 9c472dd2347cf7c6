// Freed handles, checked in JS before any call enters wasm.
//
// wasm-bindgen's release glue passes a freed object's pointer (0) into wasm, where its null check
// throws from inside wasm frames; a JS exception that unwinds through wasm frames does not restore
// the shadow-stack pointer, so every such call leaked ~110 B and a freed Robot used ~9 400 times
// killed the module. Each package entry runs `guardFreed` over the generated classes once: every
// method and getter then throws a plain Error ("this Robot was freed") without entering wasm, and
// `free()` on a freed object does nothing (as `dispose` does elsewhere). A method called on an
// object of another class (`FiveBar.prototype.ikine.call(aDelta)`) would read that object's
// memory as its own, so `this` must be an instance of the method's class as well.

function freedError(name) {
  return new Error(`this ${name} was freed (or the method was called on something that is not a ${name})`);
}

/** Wraps every method and getter of `cls.prototype` with the freed-handle check. */
export function guardFreed(cls, name) {
  const proto = cls.prototype;
  for (const key of Reflect.ownKeys(proto)) {
    if (key === 'constructor' || key === '__destroy_into_raw') continue;
    const d = Object.getOwnPropertyDescriptor(proto, key);
    if (key === 'free' || key === Symbol.dispose) {
      const free = d.value;
      d.value = function () { if (this instanceof cls && this.__wbg_ptr > 0) free.call(this); };
    } else if (typeof d.value === 'function') {
      const f = d.value;
      // fixed arity: the generated methods take at most five arguments, and a fixed-arity wrapper
      // is cheaper than rest parameters with apply on the hot path
      d.value = function (a, b, c, e, g) {
        if (!(this instanceof cls && this.__wbg_ptr > 0)) throw freedError(name);
        return f.call(this, a, b, c, e, g);
      };
    } else if (typeof d.get === 'function') {
      const get = d.get;
      d.get = function () {
        if (!(this instanceof cls && this.__wbg_ptr > 0)) throw freedError(name);
        return get.call(this);
      };
    } else {
      continue;
    }
    Object.defineProperty(proto, key, d);
  }
}

/** Guards every class among a module's exports (the generated classes all have `free`). */
export function guardAllFreed(exports) {
  for (const [name, value] of Object.entries(exports)) {
    if (typeof value === 'function' && value.prototype && typeof value.prototype.free === 'function') guardFreed(value, name);
  }
}
