/**
 * A level file that cannot be played, with the file, the field and the value that is wrong, so the error screen
 * can say exactly what to fix in Tiled (or in the JSON).
 */
export class LevelError extends Error {
  override readonly name = 'LevelError';

  /**
   * @param file the level's path (`levels/broken.tmj`)
   * @param field the JSON path of the bad field (`layers[0].data`), or '' for the file as a whole
   * @param problem what is wrong with it, quoting the value
   */
  constructor(
    readonly file: string,
    readonly field: string,
    readonly problem: string,
  ) {
    super(field ? `${file}: ${field} ${problem}` : `${file}: ${problem}`);
  }
}
