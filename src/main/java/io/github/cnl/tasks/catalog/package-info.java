/**
 * The catalogue of tasks ({@link io.github.cnl.tasks.catalog.TaskCatalog}): it rebuilds any of cnl's
 * tasks, or a user's own kind, from its {@link io.github.cnl.tasks.TaskDescription}. It sits above
 * the task packages it names, so that none of them depends on another.
 */
package io.github.cnl.tasks.catalog;
