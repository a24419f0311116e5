/**
 * procanim/planck: the {@link PhysicsAdapter} over a planck.js `World`. planck is an optional peer dependency:
 * only this entry point imports it.
 *
 * @packageDocumentation
 */
export { PlanckAdapter, type PlanckAdapterDef } from './planck/PlanckAdapter';
