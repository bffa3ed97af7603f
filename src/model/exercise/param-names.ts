/** The parameters (and attributes) that choose the mode and a generated exercise set, beside the state's (exercise/params.ts reads them). */
export const EXERCISE_PARAMS = ['mode', 'exercise', 'level', 'count'] as const;
export type ExerciseParam = (typeof EXERCISE_PARAMS)[number];
