# Plugins that break the rules, for tests/installed_plugin.py: `check` must catch each
# broken clause, and the loader must refuse a taken name and another ABI.
foreach(plugin contract_breakers takes_a_name other_abi)
  add_library(test_plugin_${plugin} MODULE ${plugin}.cpp)
  target_link_libraries(test_plugin_${plugin} PRIVATE swarmbench_algorithms swarmbench_options)
  set_target_properties(test_plugin_${plugin} PROPERTIES UNITY_BUILD OFF PREFIX "")
endforeach()
