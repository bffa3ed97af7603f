import { stepAnswered, type PlotModel } from '../model';

/** Whether a figure shows b1/b2 controls at all: Catmull-Rom's cubic pieces, once step 3 (the control points) is answered. */
export function handlesShown({ spline, answered }: Pick<PlotModel, 'spline' | 'answered'>): boolean {
  return spline.options.interpolation === 'catmull-rom' && spline.keys.length >= 2 && stepAnswered({ answered }, 3);
}
