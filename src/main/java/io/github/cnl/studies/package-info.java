/**
 * The studies of the arms, run by the experiment engine ({@link io.github.cnl.experiment}): the
 * sweep of the learner's parameters ({@code episodes.csv}, {@code summary.csv}) and the comparison
 * of inverse models ({@code compare.csv}), both defined on the axes of {@code ArmAxes} and wired in
 * {@code ArmStudies}. A learning episode of the paper's planar arm is an
 * {@code EpisodeParameters} run by {@code LearningEpisode}; the methods a comparison trains
 * are the {@code AnswerMethod}s of a registry, {@code AnswerMethods}, which also holds the
 * {@code ExploitationMethod}s a sweep's cells are answered by ({@code --exploitation}).
 *
 * <p><b>Not part of the stable API</b>: the public types of this package are public for the command line and the figures
 * only, and may change in any release.
 */
package io.github.cnl.studies;
