// Types of kinolab's JS layer (js/index.js, copied to pkg/index.js). The planners' option and
// result types are generated from the Rust types into ./kinolab.d.ts.
export * from './kinolab.js';
import * as raw from './kinolab.js';
export { raw };

type Planners = {
  [K in keyof typeof raw as (typeof raw)[K] extends (options: any) => any ? K : never]: (typeof raw)[K];
};
type Name = Exclude<keyof Planners, 'default' | 'initSync'>;
type OptionsOf<N extends Name> = Parameters<Planners[N]>[0];
type ResultOf<N extends Name> = ReturnType<Planners[N]>;

/** Instantiate the module once; later calls return the same promise. */
export function load(source?: BufferSource | URL | string): Promise<typeof raw>;

/** Call a planner by name; never throws (the core's `Error` is returned). */
export function call<N extends Name>(name: N, options: OptionsOf<N>):
  | { ok: true; value: ResultOf<N>; ms: number }
  | { ok: false; error: Error & { kind?: 'invalid-input' | 'infeasible' | 'numerical' }; ms: number };

/** A planner kept for repeated calls: fixed options merged with each call's changes. With
 *  `reuse` (dubinsPath, dubinsAirplane, eta3Spline, planVelocity), each call writes its result
 *  into the previous one (same object, same Float64Arrays while the sample count stays). */
export interface Planner<N extends Name> {
  readonly options: Partial<OptionsOf<N>>;
  set(changes: Partial<OptionsOf<N>>): this;
  plan(changes?: Partial<OptionsOf<N>>): ResultOf<N>;
}
export function planner<N extends Name>(name: N, base?: Partial<OptionsOf<N>>, settings?: { reuse?: boolean }): Planner<N>;
