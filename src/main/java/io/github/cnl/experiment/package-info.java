/**
 * Experiments on the arm study: parameter grids ({@link io.github.cnl.experiment.ParameterGrid},
 * {@link io.github.cnl.experiment.GridCell}, {@link io.github.cnl.experiment.ListOption}), the seed of
 * each experience ({@link io.github.cnl.experiment.SeedPlan}), parallel and resumable sweeps
 * ({@link io.github.cnl.experiment.Sweep}, {@link io.github.cnl.experiment.SweepRunner},
 * {@link io.github.cnl.experiment.ShardSpec}, {@link io.github.cnl.experiment.EpisodeMerge}) and their
 * CSV files ({@link io.github.cnl.experiment.EpisodesCsv}, {@link io.github.cnl.experiment.SummaryCsv}).
 *
 * <p>An experience's seed derives from the base seed, its cell's values and its number only, so that
 * a sweep's files are the same whatever the thread count, the order of the lists or the order in
 * which experiences finish (wall-time columns aside). Experiences are run through
 * {@link io.github.cnl.experiment.ExperienceRunner}, by default the arm package's
 * {@code LearningExperience.run}.
 */
package io.github.cnl.experiment;
