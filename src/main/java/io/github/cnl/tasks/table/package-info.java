/**
 * A user's own data as a learning task: a CSV table of numbers read and checked by
 * {@link io.github.cnl.tasks.table.CsvTables} (one clear
 * {@link io.github.cnl.tasks.table.InvalidTableException} per defect), the columns named as inputs
 * and outputs ({@link io.github.cnl.tasks.table.TableColumns}), the task
 * ({@link io.github.cnl.tasks.table.TableTask}) and the per-output errors of a model against the
 * training mean ({@link io.github.cnl.tasks.table.TableScore}).
 */
package io.github.cnl.tasks.table;
