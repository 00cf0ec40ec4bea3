/**
 * The seam between the learner and what it learns. A {@link io.github.cnl.tasks.LearningTask} says
 * how a sample becomes perceptions and m &ge; 1 outputs, how samples are explored, which goals are
 * asked for and how ({@link io.github.cnl.tasks.Query}), how an
 * {@link io.github.cnl.tasks.Answer} is scored, and how to describe the task so that a
 * {@link io.github.cnl.tasks.TaskFactory} rebuilds it ({@link io.github.cnl.tasks.TaskDescription}).
 * An {@link io.github.cnl.tasks.Episode} is a learner configuration, a task, a
 * {@link io.github.cnl.tasks.Protocol} and a seed; running it gives an
 * {@link io.github.cnl.tasks.EpisodeOutcome}. {@link io.github.cnl.tasks.TaskLearner} feeds the
 * context learner with a task's vectors.
 *
 * <p>The tasks themselves live below: the arms in {@code io.github.cnl.tasks.arm}, a user's table
 * in {@code io.github.cnl.tasks.table}; {@code io.github.cnl.tasks.catalog} knows them all.
 */
package io.github.cnl.tasks;
