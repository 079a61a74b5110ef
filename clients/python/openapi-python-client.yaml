# Settings of the generated layer (`generate.sh`): the package name, and no
# formatter hook, so the output depends on the spec and the pinned
# generator alone.
project_name_override: edlopt-client
package_name_override: edlopt_client_api
post_hooks: []
