/**
 * The experiment engine of the arm study. An experience is a {@link io.github.cnl.experiment.Cell}
 * (a value for every named {@link io.github.cnl.experiment.Axis} of a study's
 * {@link io.github.cnl.experiment.Schema}) and a seed, run by the study's
 * {@link io.github.cnl.experiment.ExperienceFunction}, which returns named
 * {@link io.github.cnl.experiment.Measures}. A {@link io.github.cnl.experiment.Grid} crosses lists of
 * values; a {@link io.github.cnl.experiment.Plan} adds the {@link io.github.cnl.experiment.SeedPlan}
 * and the {@link io.github.cnl.experiment.ShardSpec}; {@link io.github.cnl.experiment.Sweep} runs it
 * into a locked output directory, resumable and parallel ({@link io.github.cnl.experiment.SweepRunner}),
 * and {@link io.github.cnl.experiment.Merge} joins shards. The rows go to a
 * {@link io.github.cnl.experiment.RowsCsv} file, the plan to a {@link io.github.cnl.experiment.PlanFile},
 * and the study's other outputs ({@link io.github.cnl.experiment.ResultWriter}: the summary, a chart)
 * are written from every row at the end.
 *
 * <p>The arm's two studies ({@link io.github.cnl.experiment.ArmStudies}: the sweep of the learner's
 * parameters and the comparison of inverse models) are defined on the axes of
 * {@link io.github.cnl.experiment.ArmAxes}. An experience's seed derives from the base seed, its
 * number and the values of the seed axes that differ from their defaults only, so that a plan's
 * files are the same whatever the thread count, the order of the lists or the order in which
 * experiences finish (wall-time columns aside), and adding an axis later reseeds nothing.
 */
package io.github.cnl.experiment;
