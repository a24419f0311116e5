/**
 * procanim/ai: grid A*, behaviour trees and senses, made to run in a web worker.
 *
 * @packageDocumentation
 */
export {};
