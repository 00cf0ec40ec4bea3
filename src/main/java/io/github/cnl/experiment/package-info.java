/**
 * The experiment engine, generic over what an episode runs. An episode is a {@code Cell}
 * (a value for every named {@code Axis} of a study's {@code Schema}) and a seed, run by the study's
 * {@code EpisodeFunction}, which returns named {@code Measures}. A {@code Grid} crosses lists of
 * values; a {@code Plan} adds the {@code SeedPlan} and the {@code ShardSpec}; {@code Sweep} runs it
 * into a locked output directory, resumable and parallel ({@code SweepRunner}), and {@code Merge}
 * joins shards. The rows go to a {@code RowsCsv} file, the plan to a {@code PlanFile}, and the
 * study's other outputs ({@code ResultWriter}: the summary, a chart) are written from every row at
 * the end. Every output path goes through {@code OutputPaths} and {@code StudyDirectory}: nothing is
 * written through a link, into an input or into a directory another command made.
 *
 * <p>An episode's seed derives from the base seed, its number and the values of the seed axes
 * that differ from their defaults only, so that a plan's files are the same whatever the thread
 * count, the order of the lists or the order in which episodes finish (wall-time columns aside),
 * and adding an axis later reseeds nothing.
 *
 * <p>The studies of the arms are in {@link io.github.cnl.studies}, the command line in
 * {@link io.github.cnl.cli}, the figures in {@link io.github.cnl.figures}.
 * <b>Not part of the stable API</b>: the public types of this package are public for those packages
 * only and may change in any release; the commands, options, files and CSV columns are the stable
 * interface.
 */
package io.github.cnl.experiment;
